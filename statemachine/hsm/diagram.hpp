// Diagrams generated from the very tables a machine runs, so that a committed
// diagram compared in a test cannot drift from the code.
//
// Both formats nest composite states, draw initial arrows, and label edges
// "Event [guard]", with " / H" for an entry through shallow history and
// " (internal)" for an internal transition, drawn as a self-loop: an internal
// transition is behaviour too, and the diagram is what tests are checked
// against. Output follows table order only, so it is byte-for-byte stable.
#pragma once

#include <string>

#include "hsm/topology.hpp"

namespace autochroma::hsm {

// Mermaid stateDiagram-v2: `state X { ... }` for composites, `[*] --> Child`
// for initials, each edge inside the innermost composite holding both ends.
std::string toMermaid(const Topology& topology);

// Graphviz digraph: `subgraph cluster_X` for composites, whose initial point
// is the node named X; edges to or from a composite are clipped at its
// cluster (compound=true with lhead / ltail).
std::string toGraphviz(const Topology& topology);

}  // namespace autochroma::hsm
