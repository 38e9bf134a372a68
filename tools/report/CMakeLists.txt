# The prediction's report: guide values for ground vibration and the Markdown report.
add_library(vibration_criteria STATIC vibration_criteria.cpp vibration_dose.cpp population_statistics.cpp)
target_include_directories(vibration_criteria PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vibration_criteria PRIVATE bumpwave_io)
bumpwave_warnings(vibration_criteria)

# What the report says of the soil run, from its record (tested on its own).
add_library(report_soil_record STATIC soil_record.cpp insertion_loss.cpp)
target_include_directories(report_soil_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(report_soil_record PUBLIC bumpwave_io PRIVATE fmt::fmt)
bumpwave_warnings(report_soil_record)

add_executable(prediction_report prediction_report.cpp html_page.cpp)
target_link_libraries(prediction_report PRIVATE vibration_criteria report_soil_record bumpwave_io fmt::fmt
  CLI11::CLI11)
bumpwave_warnings(prediction_report)
