#include "io/cspace_dump.h"

#include <cstdio>
#include <filesystem>

#include "io/json_writer.h"
#include "io/result_record.h"

namespace anthroplan {

void write_cspace_dump(const std::string& dir, const Figure& figure, const GroupSnapshot& snap) {
  const CspaceGrid& grid = *snap.grid;
  const GroupSpec& spec = *snap.spec;
  const GroupSearchResult& r = *snap.result;
  Json j;
  j.begin_object();
  j.key("format").value("anthroplan-cspace/1");
  j.key("group").value(snap.group);
  j.key("branch").value(spec.branch);
  j.key("lookahead").value(snap.lookahead);
  j.key("method").value(snap.method);
  j.key("axes").begin_array();
  for (int a = 0; a < grid.dims(); ++a) {
    const int joint = a - (spec.has_parameter ? 1 : 0);
    j.begin_object();
    j.key("name").value(joint < 0 ? std::string("t") : figure.dof_names()[spec.dofs[joint]]);
    j.key("lo").value(grid.axes()[a].lo);
    j.key("hi").value(grid.axes()[a].hi);
    j.key("cells").value(grid.axes()[a].cells);
    j.end_object();
  }
  j.end_array();
  std::string cells(static_cast<size_t>(grid.cell_count()), '0');
  for (int64_t c = 0; c < grid.cell_count(); ++c) cells[c] = static_cast<char>('0' + grid.state(c));
  j.key("cells").value(cells);
  j.key("found").value(r.found);
  j.key("failure").value(r.failure);
  j.key("clearance_cells_used").value(r.clearance_cells_used);
  j.key("regions").value(r.regions);
  j.key("region_of_cell").begin_array();
  for (int reg : r.region_of_cell) j.value(reg);
  j.end_array();
  j.key("region_graph").begin_array();
  for (const auto& [a, b] : r.region_graph) j.begin_array().value(a).value(b).end_array();
  j.end_array();
  j.key("region_sequence").begin_array();
  for (int reg : r.region_sequence) j.value(reg);
  j.end_array();
  j.key("path").begin_array();
  for (const auto& p : r.path) {
    j.begin_array();
    for (double x : p) j.value(x);
    j.end_array();
  }
  j.end_array();
  j.end_object();
  char name[32];
  std::snprintf(name, sizeof name, "group_%02d.json", snap.group);
  write_file_atomically((std::filesystem::path(dir) / name).string(), j.str() + "\n");
}

}  // namespace anthroplan
