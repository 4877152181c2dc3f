#include "hsm/diagram.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace autochroma::hsm {
namespace {

// The tree and the edges grouped by the block (composite state, or the
// diagram itself) each one is drawn in. Slot stateCount() stands for the top.
class Layout {
 public:
  explicit Layout(const Topology& t) : t_(t), top_(t.stateCount()) {
    children_.resize(top_ + 1);
    edges_.resize(top_ + 1);
    for (size_t s = 0; s < t.stateCount(); ++s) {
      children_[slot(t.parent(static_cast<StateId>(s)))].push_back(static_cast<StateId>(s));
    }
    const std::vector<EdgeShape>& edges = t.edges();
    for (size_t i = 0; i < edges.size(); ++i) {
      const StateId target = edges[i].target == kNoState ? edges[i].source : edges[i].target;
      edges_[slot(home(edges[i].source, target))].push_back(i);
    }
  }

  size_t slot(StateId block) const { return block == kNoState ? top_ : block; }
  const std::vector<StateId>& children(StateId block) const { return children_[slot(block)]; }
  const std::vector<size_t>& edges(StateId block) const { return edges_[slot(block)]; }
  StateId initialOf(StateId block) const {
    return block == kNoState ? t_.initial() : t_.initialChild(block);
  }
  // `inner` is `outer` or one of its descendants.
  bool within(StateId inner, StateId outer) const {
    for (StateId a = inner; a != kNoState; a = t_.parent(a)) {
      if (a == outer) return true;
    }
    return false;
  }

 private:
  int depthOf(StateId s) const { return s == kNoState ? -1 : t_.depth(s); }

  // The innermost composite that strictly contains both ends, so that each
  // edge is drawn where both of its states are already declared.
  StateId home(StateId a, StateId b) const {
    StateId x = t_.parent(a);
    StateId y = t_.parent(b);
    while (depthOf(x) > depthOf(y))
      x = t_.parent(x);
    while (depthOf(y) > depthOf(x))
      y = t_.parent(y);
    while (x != y) {
      x = t_.parent(x);
      y = t_.parent(y);
    }
    return x;
  }

  const Topology& t_;
  size_t top_;
  std::vector<std::vector<StateId>> children_;
  std::vector<std::vector<size_t>> edges_;
};

std::string label(const Topology& t, const EdgeShape& e) {
  const char* event = t.eventName(e.event);
  std::string text = event != nullptr ? event : std::to_string(e.event);
  if (e.guarded) text += std::string(" [") + (e.guard_name != nullptr ? e.guard_name : "?") + "]";
  if (e.to_history) text += " / H";
  if (e.target == kNoState) text += " (internal)";
  return text;
}

std::string indent(int level) {
  return std::string(static_cast<size_t>(level) * 4, ' ');
}

// Mermaid ends a label at ':' or ';' and reads '#' as the start of an entity
// code, so those become entity codes themselves.
std::string mermaidText(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case ':':
        out += "#58;";
        break;
      case ';':
        out += "#59;";
        break;
      case '#':
        out += "#35;";
        break;
      case '\n':
      case '\r':
        out += ' ';
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

void mermaidBlock(const Topology& t, const Layout& layout, StateId block, int level,
                  std::string& out) {
  out += indent(level) + "[*] --> " + t.shape(layout.initialOf(block)).name + "\n";
  for (StateId child : layout.children(block)) {
    const char* name = t.shape(child).name;
    if (t.hasChildren(child)) {
      out += indent(level) + "state " + name + " {\n";
      mermaidBlock(t, layout, child, level + 1, out);
      out += indent(level) + "}\n";
    } else {
      out += indent(level) + name + "\n";
    }
  }
  for (size_t i : layout.edges(block)) {
    const EdgeShape& e = t.edges()[i];
    const StateId target = e.target == kNoState ? e.source : e.target;
    out += indent(level) + t.shape(e.source).name + " --> " + t.shape(target).name + " : " +
           mermaidText(label(t, e)) + "\n";
  }
}

void graphvizBlock(const Topology& t, const Layout& layout, StateId block, int level,
                   std::string& out) {
  // The top's initial point is "[*]", which no state can be called; a
  // composite's initial point is the composite's own node.
  const std::string point = block == kNoState ? "[*]" : t.shape(block).name;
  out += indent(level) + quoted(point) + " [shape=point];\n";
  out += indent(level) + quoted(point) + " -> " + quoted(t.shape(layout.initialOf(block)).name) +
         ";\n";
  for (StateId child : layout.children(block)) {
    const std::string name = t.shape(child).name;
    if (t.hasChildren(child)) {
      out += indent(level) + "subgraph " + quoted("cluster_" + name) + " {\n";
      out += indent(level + 1) + "label=" + quoted(name) + ";\n";
      graphvizBlock(t, layout, child, level + 1, out);
      out += indent(level) + "}\n";
    } else {
      out += indent(level) + quoted(name) + ";\n";
    }
  }
  for (size_t i : layout.edges(block)) {
    const EdgeShape& e = t.edges()[i];
    const StateId target = e.target == kNoState ? e.source : e.target;
    std::string attributes = "label=" + quoted(label(t, e));
    if (t.hasChildren(e.source) && !layout.within(target, e.source)) {
      attributes +=
          std::string(", ltail=") + quoted(std::string("cluster_") + t.shape(e.source).name);
    }
    if (t.hasChildren(target) && !layout.within(e.source, target)) {
      attributes +=
          std::string(", lhead=") + quoted(std::string("cluster_") + t.shape(target).name);
    }
    out += indent(level) + quoted(t.shape(e.source).name) + " -> " + quoted(t.shape(target).name) +
           " [" + attributes + "];\n";
  }
}

}  // namespace

std::string toMermaid(const Topology& topology) {
  const Layout layout(topology);
  std::string out = "stateDiagram-v2\n";
  mermaidBlock(topology, layout, kNoState, 1, out);
  return out;
}

std::string toGraphviz(const Topology& topology) {
  const Layout layout(topology);
  std::string out = "digraph hsm {\n";
  out += indent(1) + "compound=true;\n";
  out += indent(1) + "node [shape=box, style=rounded];\n";
  graphvizBlock(topology, layout, kNoState, 1, out);
  out += "}\n";
  return out;
}

}  // namespace autochroma::hsm
