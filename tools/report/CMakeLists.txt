# The prediction's report: guide values for ground vibration and the Markdown report.
add_library(vibration_criteria STATIC vibration_criteria.cpp vibration_dose.cpp)
target_include_directories(vibration_criteria PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vibration_criteria PRIVATE bumpwave_io)
bumpwave_warnings(vibration_criteria)

add_executable(prediction_report prediction_report.cpp html_page.cpp soil_record.cpp)
target_link_libraries(prediction_report PRIVATE vibration_criteria bumpwave_io fmt::fmt
  CLI11::CLI11)
bumpwave_warnings(prediction_report)
