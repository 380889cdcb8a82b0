// Generated JSON Schemas of vehicle and system files (docs/vehicle.schema.json,
// docs/system.schema.json): body kinds from their declarations (vehicle.cpp),
// the rest of the format as docs/vehicle-format.md describes it. A second,
// independent reader: tools/check_schema.py validates the shipped files.
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>

#include <hydronet/base/limits.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

// A body: its name and kind, then the keys of that kind (if kind = K then ...).
json body_schema() {
  json kinds = json::array();
  json all_of = json::array();
  for (const BodyKindSpec& k : body_kind_specs()) {
    kinds.push_back(k.name);
    json props = {{"name", {{"type", "string"}}}, {"kind", {{"const", k.name}}}};
    json required = json::array({"name", "kind"});
    for (const auto& p : k.params) props[p.name] = param_json_schema(p);
    for (const auto& f : k.fields) {
      json fs = f.schema;
      if (!fs.contains("description")) fs["description"] = f.doc;
      props[f.key] = fs;
      if (f.required) required.push_back(f.key);
    }
    json then = {{"description", k.summary},
                 {"properties", props},
                 {"required", required},
                 {"additionalProperties", false}};
    all_of.push_back({{"if", {{"properties", {{"kind", {{"const", k.name}}}}}}}, {"then", then}});
  }
  return {{"type", "object"},
          {"required", {"name", "kind"}},
          {"properties",
           {{"name", {{"type", "string"}, {"minLength", 1}, {"not", {{"const", "ground"}}}}},
            {"kind", {{"enum", kinds}}}}},
          {"allOf", all_of}};
}

json number_or_reference(const std::string& doc) {
  return {{"description", doc},
          {"anyOf", json::array({{{"type", "number"}},
                                 {{"$ref", "#/definitions/quantity"}},
                                 {{"$ref", "#/definitions/parameter_reference"}}})}};
}

json element_schema() {
  auto point = [](const std::string& doc) {
    return json{{"$ref", "#/definitions/point"}, {"description", doc}};
  };
  auto nonnegative = [](const std::string& doc) {
    return json{{"description", doc},
                {"anyOf", json::array({{{"type", "number"}, {"minimum", 0}},
                                       {{"$ref", "#/definitions/quantity"}},
                                       {{"$ref", "#/definitions/parameter_reference"}}})}};
  };
  const json common = {
      {"name", {{"type", "string"}, {"minLength", 1}}}, {"a", point("end a")}, {"b", point("end b")}};
  json spring = common, damper = common;
  spring["type"] = {{"const", "spring"}};
  spring["stiffness"] = nonnegative("stiffness [N m^-1] between the points' motions");
  damper["type"] = {{"const", "damper"}};
  damper["damping"] = nonnegative("damping [N s m^-1] between the points' motions");
  const json tyre = {{"name", {{"type", "string"}, {"minLength", 1}}},
                     {"type", {{"const", "tyre"}}},
                     {"point", point("the contact point's body point")},
                     {"road", {{"type", "string"}, {"description", "a road input name"}}},
                     {"stiffness", nonnegative("tyre stiffness [N m^-1]")},
                     {"damping", nonnegative("tyre damping [N s m^-1], default 0")}};
  auto variant = [](const char* type, const json& props, const json& required) {
    return json{{"if", {{"properties", {{"type", {{"const", type}}}}}}},
                {"then", {{"properties", props}, {"required", required}, {"additionalProperties", false}}}};
  };
  return {{"type", "object"},
          {"required", {"name", "type"}},
          {"properties", {{"type", {{"enum", {"spring", "damper", "tyre"}}}}}},
          {"allOf", json::array({variant("spring", spring, {"name", "type", "a", "b", "stiffness"}),
                                 variant("damper", damper, {"name", "type", "a", "b", "damping"}),
                                 variant("tyre", tyre, {"name", "type", "point", "road", "stiffness"})})}};
}

json wheel_stations_schema() {
  const json corner = {{"type", "object"},
                       {"required", {"strut", "tyre"}},
                       {"additionalProperties", false},
                       {"properties", {{"strut", {{"type", "string"}}}, {"tyre", {{"type", "string"}}}}}};
  return {{"type", "object"},
          {"required", {"corners", "a", "b", "b_wm", "b_wr"}},
          {"additionalProperties", false},
          {"properties",
           {{"corners",
             {{"type", "array"},
              {"minItems", 6},
              {"maxItems", 6},
              {"items", corner},
              {"description", "the corners fl, fr, ml, mr, rl, rr"}}},
            {"a", number_or_reference("CG to front axle [m] (> 0)")},
            {"b", number_or_reference("CG to bogie pivot [m] (> 0)")},
            {"b_wm", number_or_reference("pivot to middle axle [m] (> 0)")},
            {"b_wr", number_or_reference("pivot to rear axle [m] (> 0)")}}}};
}

json lateral_schema() {
  const json sprung = {{"type", "object"},
                       {"required", {"body", "cg_height"}},
                       {"additionalProperties", false},
                       {"properties",
                        {{"body", {{"type", "string"}, {"description", "a rigid body with a roll DOF"}}},
                         {"cg_height", number_or_reference("sprung-mass CG above the ground [m] (> 0)")}}}};
  const json axle = {
      {"type", "object"},
      {"required", {"body", "cg_height", "roll_centre_height"}},
      {"additionalProperties", false},
      {"properties",
       {{"body", {{"type", "string"}, {"description", "an axle body"}}},
        {"cg_height", number_or_reference("unsprung CG above the ground [m] (> 0; the wheel radius)")},
        {"roll_centre_height", number_or_reference("roll centre above the ground [m]")}}}};
  return {
      {"type", "object"},
      {"required", {"sprung", "axles"}},
      {"additionalProperties", false},
      {"description",
       "heights that say how a lateral acceleration loads the DOFs (docs/vehicle-format.md, Lateral load)"},
      {"properties", {{"sprung", sprung}, {"axles", {{"type", "array"}, {"minItems", 1}, {"items", axle}}}}}};
}

}  // namespace

json vehicle_schema() {
  json defs;
  defs["parameter_reference"] = parameter_reference_schema();
  defs["quantity"] = quantity_schema();
  defs["point"] = {{"type", "object"},
                   {"required", {"body"}},
                   {"additionalProperties", false},
                   {"description", "a point of a body (or \"ground\"); x and y default to 0"},
                   {"properties",
                    {{"body", {{"type", "string"}}},
                     {"x", number_or_reference("x [m], forward")},
                     {"y", number_or_reference("y [m], to the left")}}}};
  defs["body"] = body_schema();
  defs["element"] = element_schema();
  const json road_input = {{"type", "object"},
                           {"required", {"name", "x", "y"}},
                           {"additionalProperties", false},
                           {"properties",
                            {{"name", {{"type", "string"}}},
                             {"x", number_or_reference("contact x [m]")},
                             {"y", number_or_reference("contact y [m]")}}}};
  const json strut = {{"type", "object"},
                      {"required", {"name", "body_point", "axle_point"}},
                      {"additionalProperties", false},
                      {"properties",
                       {{"name", {{"type", "string"}}},
                        {"body_point", {{"$ref", "#/definitions/point"}}},
                        {"axle_point", {{"$ref", "#/definitions/point"}}}}}};
  return {{"$schema", "http://json-schema.org/draft-07/schema#"},
          {"$comment", "Generated by `hydronet components --vehicle-schema`. Do not edit by hand."},
          {"title", "hydronet vehicle"},
          {"description",
           "A linear vehicle model with mechanical ports: bodies and their DOFs, springs, dampers, tyres, "
           "road inputs and struts. See docs/vehicle-format.md."},
          {"type", "object"},
          {"required", {"bodies"}},
          {"additionalProperties", false},
          {"properties",
           {{"$schema", {{"type", "string"}}},
            {"description", {{"type", "string"}}},
            {"parameters",
             {{"type", "object"},
              {"propertyNames", {{"pattern", "^[A-Za-z_][A-Za-z0-9_]*$"}}},
              {"additionalProperties", parameter_definition_schema()}}},
            {"bodies", {{"type", "array"}, {"minItems", 1}, {"items", {{"$ref", "#/definitions/body"}}}}},
            {"elements", {{"type", "array"}, {"items", {{"$ref", "#/definitions/element"}}}}},
            {"road_inputs", {{"type", "array"}, {"items", road_input}}},
            {"struts", {{"type", "array"}, {"items", strut}}},
            {"wheel_stations", wheel_stations_schema()},
            {"lateral", lateral_schema()}}},
          {"definitions", defs}};
}

json system_schema() {
  return {
      {"$schema", "http://json-schema.org/draft-07/schema#"},
      {"$comment", "Generated by `hydronet components --system-schema`. Do not edit by hand."},
      {"title", "hydronet system"},
      {"description",
       "A netlist on a vehicle: which netlist mechanical node attaches to which vehicle strut, parameter "
       "overrides and the operating point. See docs/vehicle-format.md (System files)."},
      {"type", "object"},
      {"required", {"vehicle"}},
      {"additionalProperties", false},
      {"dependencies", {{"attach", {"netlist"}}, {"netlist", {"attach"}}}},
      {"properties",
       {{"$schema", {{"type", "string"}}},
        {"description", {{"type", "string"}}},
        {"vehicle", {{"type", "string"}, {"description", "the vehicle file, relative to the system file"}}},
        {"netlist", {{"type", "string"}, {"description", "the netlist, relative to the system file"}}},
        {"attach",
         {{"type", "object"},
          {"description", "{NETLIST_MECHANICAL_NODE: VEHICLE_STRUT}; every mechanical node attached"},
          {"additionalProperties", {{"type", "string"}}}}},
        {"parameters",
         {{"type", "object"},
          {"description",
           "overrides of netlist and vehicle parameters: numbers (SI) or quantities \"35 bar\""},
          {"additionalProperties", {{"anyOf", json::array({{{"type", "number"}}, quantity_schema()})}}}}},
        {"operating_point",
         {{"type", "object"},
          {"additionalProperties", false},
          {"properties",
           {{"speed_kmh",
             {{"type", "number"},
              {"minimum", OperatingPoint::min_speed_kmh},
              {"maximum", OperatingPoint::max_speed_kmh},
              {"default", 72}}}}}}},
        {"modes",
         {{"type", "object"},
          {"additionalProperties", false},
          {"properties",
           {{"lumped_segments",
             {{"type", "integer"}, {"minimum", 1}, {"maximum", kMaxLumpedSegments}, {"default", 4}}}}}}}}}};
}

}  // namespace hydronet
