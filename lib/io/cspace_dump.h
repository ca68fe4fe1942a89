#pragma once
/// `anthroplan plan --dump-cspace DIR`: each group's Cspace as the planner searched it, for pictures
/// (analysis/cspace_pictures.py draws the paper's Figures 5 and 6 from it).
///
/// DIR/group_KK.json (KK the group's index, two digits; a group searched again overwrites its file, so the
/// files hold the searches the plan kept):
///   {"format": "anthroplan-cspace/1", "group": K, "branch": "right_arm", "lookahead": true,
///    "method": "regions" | "cells" | "straight_line" (planner.h, GroupSnapshot),
///    "axes": [{"name": "t" | JOINT, "lo": .., "hi": .., "cells": N}, ...],   // axis 0 varies slowest
///    "cells": "0121...",            // per cell: 0 unknown (lazy), 1 free, 2 forbidden; last axis fastest
///    "clearance_cells_used": C, "found": true, "failure": "",
///    "regions": R, "region_of_cell": [..] (-1: not admissible at C; empty for a cell search),
///    "region_graph": [[a, b], ...], "region_sequence": [..],
///    "path": [[t, q1, ...], ...]}   // Cspace points (axis units), start first
#include <string>

#include "planner/planner.h"

namespace anthroplan {

/// Writes the snapshot to DIR/group_KK.json, atomically. @throws std::runtime_error when it cannot.
void write_cspace_dump(const std::string& dir, const Figure& figure, const GroupSnapshot& snapshot);

}  // namespace anthroplan
