#include <hydronet/vehicle/system_diagram.hpp>

#include <map>
#include <vector>

namespace hydronet {

std::string system_diagram(const System& system, const Registry& registry) {
  const SystemModel model = system.build(registry, SystemBuildOptions::frequency_domain());
  DiagramExtras extras;
  extras.title = system.file();
  extras.anchors_label = "vehicle " + model.vehicle.file;
  // Every strut of the vehicle, with the netlist nodes attached to it.
  std::map<int, std::vector<std::string>> attached;
  for (const Attachment& a : model.attachments) attached[a.strut].push_back(a.node);
  for (std::size_t i = 0; i < model.vehicle.struts.size(); ++i) {
    const VehicleStrut& s = model.vehicle.struts[i];
    extras.anchors.push_back(
        {s.name,
         {"strut " + s.name, "x = " + engineering_value(s.x, "m") + ", y = " + engineering_value(s.y, "m")},
         attached[static_cast<int>(i)]});
  }
  return netlist_diagram(system.netlist(), registry, extras);
}

}  // namespace hydronet
