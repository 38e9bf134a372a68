#include "element_values.h"

namespace mbsgen {

int ValueLayout::first(const std::string& owner, const std::string& field) const {
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i].owner == owner && slots[i].field == field) return static_cast<int>(i);
  return -1;
}

int ValueLayout::count(const std::string& owner, const std::string& field) const {
  int n = 0;
  for (const auto& s : slots) n += s.owner == owner && s.field == field;
  return n;
}

ValueLayout value_layout(const Model& model) {
  ValueLayout layout;
  auto add = [&](const std::string& owner, const std::vector<Field>& fields) {
    for (const Field& f : fields)
      for (const auto& value : f.values) layout.slots.push_back({owner, f.name, value});
  };
  for (const auto& f : model.forces) add(f.name, f.fields);
  for (const auto& t : model.tyres) add(t.name, t.fields);
  if (!model.gravity.text.empty()) layout.slots.push_back({"", "gravity", model.gravity});
  // A requirement's value is left - (right), compared with zero.
  for (const auto& r : model.requirements)
    layout.slots.push_back(
        {"", "require " + r.comparison, {r.left.text + " - (" + r.right.text + ")", r.left.where}});
  return layout;
}

}  // namespace mbsgen
