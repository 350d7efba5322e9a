#include "types_command.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include "exit_codes.hpp"
#include "model/component_registry.hpp"

namespace msim {

int types_command(const std::string& name) {
  using hamilton::ComponentType;
  const hamilton::ComponentRegistry registry = hamilton::ComponentRegistry::builtin();
  if (name.empty()) {
    std::size_t width = 0;
    for (const ComponentType& t : registry.types()) width = std::max(width, t.name.size());
    for (const ComponentType& t : registry.types())
      std::printf("%-*s  %-7s  %s\n", static_cast<int>(width), t.name.c_str(),
                  hamilton::kind_name(t.kind), t.summary.c_str());
    return kSuccess;
  }
  std::vector<const ComponentType*> found;
  std::vector<std::string> names;
  for (const ComponentType& t : registry.types()) {
    if (t.name == name) found.push_back(&t);
    names.push_back(t.name);
  }
  if (found.empty()) {
    std::string reason = "types: unknown type '" + name + "'";
    if (const auto hint = hamilton::closest_match(name, names))
      reason += "; did you mean '" + *hint + "'?";
    std::cerr << reason << " (multibody-sim types lists them)\n";
    return kBadInput;
  }
  for (const ComponentType* t : found) {
    std::printf("%s (%s): %s\n", t->name.c_str(), hamilton::kind_name(t->kind), t->summary.c_str());
    std::size_t key = 5, unit = 4, fallback = 7;
    for (const auto& f : t->fields) {
      key = std::max(key, f.key.size());
      unit = std::max(unit, f.unit.size());
      fallback = std::max(fallback, f.fallback.empty() ? 8 : f.fallback.size());
    }
    std::printf("  %-*s  %-*s  %-*s  %s\n", static_cast<int>(key), "field", static_cast<int>(unit),
                "unit", static_cast<int>(fallback), "default", "meaning");
    for (const auto& f : t->fields)
      std::printf("  %-*s  %-*s  %-*s  %s\n", static_cast<int>(key), f.key.c_str(),
                  static_cast<int>(unit), f.unit.empty() ? "-" : f.unit.c_str(),
                  static_cast<int>(fallback), f.fallback.empty() ? "required" : f.fallback.c_str(),
                  f.meaning.c_str());
    if (t->urdf) {
      std::string list;
      for (const std::string& u : t->urdf->urdf_types)
        list += (list.empty() ? "<joint type=\"" : ", <joint type=\"") + u + "\">";
      std::printf("  URDF: %s loads as this type\n", list.c_str());
    }
    if (t->urdf_mimic) std::printf("  URDF: <mimic> loads as this type\n");
    if (t->urdf_damping) std::printf("  URDF: <dynamics damping> loads as this type\n");
  }
  return kSuccess;
}

}  // namespace msim
