#include "scenarios/mobile_manipulator/behaviour_diagram.h"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <set>
#include <sstream>

namespace scenarios {
namespace {

// Box text is 10-13 px DejaVu Sans; widths are estimated from character counts (no font metrics in an SVG writer):
// 6.4 px per character at 11 px, on the generous side so that text stays inside its box.
constexpr double kCharWidth = 6.4;
constexpr double kTrack = 9.0;       // spacing of parallel arrows in a gap or lane
constexpr double kHeader = 62.0;     // name, skill line, runs line, failed line (+ kLine with a params line)
constexpr double kLine = 13.0;
constexpr double kRow = 17.0;        // one outcome row
constexpr double kMargin = 16.0;
constexpr double kMinGap = 40.0;
constexpr double kMinLane = 30.0;
const char* const kInk = "#1f4e79";
const char* const kRed = "#c62828";
const char* const kGrey = "#a8a8a8";

std::string Esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string ParamText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Node {
  bool terminal = false;
  const control::BehaviourState* state = nullptr;
  std::string name;
  std::vector<std::string> rows;  // states: outcome rows (transitions, then outcomes seen without one)
  std::string skill_line, params_line;
  double header = kHeader;
  int col = -1, row = -1;
  double x = 0, y = 0, w = 0, h = 0;
  // Counts over the traces.
  int runs = 0, entries = 0, failed = 0, exhausted = 0, foreign = 0;
};

struct Edge {
  int src = 0, dst = 0;
  std::string outcome;
  int port = 0;  // row index in the source box
  int runs = 0, times = 0;
  bool to_failure = false;
  bool direct = false;  // target in the next column: enters its left side
  int lane = -1;        // else: the lane it runs along, entering the target's top (lane == row) or bottom
  int gap_track = 0, lane_track = 0, slot = 0, slots = 1;
};

}  // namespace

std::string BehaviourDiagramSvg(const control::Behaviour& b, const std::vector<control::BehaviourTrace>& traces) {
  // --- Nodes: the states, then the behaviour outcomes (and any outcome a trace ended in that is not declared).
  std::vector<Node> nodes;
  std::map<std::string, int> state_node, terminal_node;
  for (const auto& s : b.states) {
    if (state_node.count(s.name)) continue;  // a duplicate cannot be reached by name
    Node n;
    n.state = &s;
    n.name = s.name;
    if (s.transitions.count("succeeded")) n.rows.push_back("succeeded");
    for (const auto& kv : s.transitions)
      if (kv.first != "succeeded") n.rows.push_back(kv.first);
    n.skill_line = "skill " + s.skill;
    if (s.max_entries > 1) n.skill_line += ", \u2264" + std::to_string(s.max_entries) + " entries";
    for (const auto& kv : s.params) {
      n.params_line += (n.params_line.empty() ? "" : "  ") + kv.first + "=" + ParamText(kv.second);
    }
    if (!n.params_line.empty()) n.header += kLine;
    state_node[s.name] = static_cast<int>(nodes.size());
    nodes.push_back(n);
  }
  std::vector<std::string> terminals = b.outcomes;
  for (const auto& t : traces)
    if (std::find(terminals.begin(), terminals.end(), t.outcome) == terminals.end()) terminals.push_back(t.outcome);
  for (const auto& o : terminals) {
    Node n;
    n.terminal = true;
    n.name = o;
    terminal_node[o] = static_cast<int>(nodes.size());
    nodes.push_back(n);
  }
  const std::string success = b.outcomes.empty() ? "" : b.outcomes.front();

  // --- Counts.
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> taken;  // (state, outcome) -> (runs, times)
  for (const auto& t : traces) {
    std::set<std::pair<std::string, std::string>> this_run;
    std::set<std::string> visited;
    for (const auto& step : t.steps) {
      const auto sn = state_node.find(step.state);
      if (sn == state_node.end()) continue;
      Node& n = nodes[sn->second];
      ++n.entries;
      visited.insert(step.state);
      if (n.state->transitions.count(step.outcome)) {
        ++taken[{step.state, step.outcome}].second;
        this_run.insert({step.state, step.outcome});
      } else if (std::find(n.rows.begin(), n.rows.end(), step.outcome) == n.rows.end()) {
        n.rows.push_back(step.outcome);  // outside the catalogue: shown, in red, with no arrow
      }
    }
    for (const auto& k : this_run) ++taken[k].first;
    for (const auto& v : visited) ++nodes[state_node.at(v)].runs;
    ++nodes[terminal_node.at(t.outcome)].runs;
    if (t.outcome != success) {
      const auto fs = state_node.find(t.failed_state);
      if (fs != state_node.end()) ++nodes[fs->second].failed;
      // Exhausted: the last step's transition leads to a state (the run ended entering it, not at an outcome).
      bool exhausted = false, foreign = false;
      if (!t.steps.empty()) {
        const auto last = state_node.find(t.steps.back().state);
        if (last != state_node.end()) {
          const auto& tr = nodes[last->second].state->transitions;
          const auto it = tr.find(t.steps.back().outcome);
          exhausted = it != tr.end() && state_node.count(it->second);
          foreign = it == tr.end();
        }
      }
      Node& term = nodes[terminal_node.at(t.outcome)];
      term.exhausted += exhausted;
      term.foreign += foreign;
      if (fs != state_node.end()) nodes[fs->second].exhausted += exhausted;
    }
  }

  // --- Layers: the success chain on row 0, then breadth-first the other states below the state they leave from
  // (same column below a chain state, the next column below an off-chain one), the outcomes in a last column.
  std::map<std::pair<int, int>, int> at;  // (col, row) -> node
  const auto place = [&](int n, int col, int row) {
    nodes[n].col = col;
    nodes[n].row = row;
    at[{col, row}] = n;
  };
  const auto free_row = [&](int col) {
    int r = 1;
    while (at.count({col, r})) ++r;
    return r;
  };
  const auto next_states = [&](int n) {
    std::vector<int> out;
    for (const auto& o : nodes[n].rows) {
      const auto t = nodes[n].state->transitions.find(o);
      if (t == nodes[n].state->transitions.end()) continue;
      const auto s = state_node.find(t->second);
      if (s != state_node.end()) out.push_back(s->second);
    }
    return out;
  };
  int n_cols = 0;
  if (state_node.count(b.initial)) {
    int cur = state_node.at(b.initial);
    while (nodes[cur].col < 0) {
      place(cur, n_cols++, 0);
      const auto t = nodes[cur].state->transitions.find("succeeded");
      if (t == nodes[cur].state->transitions.end() || !state_node.count(t->second)) break;
      cur = state_node.at(t->second);
    }
    std::deque<int> queue{state_node.at(b.initial)};
    std::set<int> seen{queue.front()};
    while (!queue.empty()) {
      const int u = queue.front();
      queue.pop_front();
      for (int v : next_states(u)) {
        if (!seen.insert(v).second) continue;
        queue.push_back(v);
        if (nodes[v].col >= 0) continue;
        const int col = nodes[u].row == 0 ? nodes[u].col : nodes[u].col + 1;
        place(v, col, free_row(col));
        n_cols = std::max(n_cols, col + 1);
      }
    }
  }
  for (size_t n = 0; n < nodes.size(); ++n) {  // unreachable states (an unvalidated behaviour)
    if (!nodes[n].terminal && nodes[n].col < 0) {
      place(static_cast<int>(n), 0, free_row(0));
      n_cols = std::max(n_cols, 1);
    }
  }
  const int term_col = n_cols++;
  for (size_t k = 0; k < terminals.size(); ++k) place(terminal_node.at(terminals[k]), term_col, static_cast<int>(k));
  int n_rows = 0;
  for (const auto& n : nodes) n_rows = std::max(n_rows, n.row + 1);

  // --- Box sizes.
  std::vector<double> col_w(n_cols, 130.0);
  for (auto& n : nodes) {
    if (n.terminal) {
      double& w = col_w[n.col];
      w = std::max(w, std::max(kCharWidth * 13.0 / 11.0 * n.name.size() + 30.0, kCharWidth * 17));
      n.h = n.exhausted + n.foreign > 0 ? 58.0 : 44.0;
    } else {
      double& w = col_w[n.col];
      w = std::max(w, kCharWidth * 13.0 / 11.0 * n.name.size() + 20.0);
      w = std::max(w, kCharWidth * 10.0 / 11.0 * std::max(n.skill_line.size(), n.params_line.size()) + 16.0);
      for (const auto& r : n.rows) w = std::max(w, kCharWidth * (r.size() + 9) + 16.0);
      n.h = n.header + kRow * n.rows.size() + 6.0;
    }
  }
  for (auto& n : nodes) n.w = col_w[n.col];

  // --- Edges and their routes (topology first: which gap, lane, track and slot; coordinates after).
  std::vector<Edge> edges;
  for (size_t s = 0; s < nodes.size(); ++s) {
    const Node& n = nodes[s];
    if (n.terminal) continue;
    for (size_t r = 0; r < n.rows.size(); ++r) {
      const auto t = n.state->transitions.find(n.rows[r]);
      if (t == n.state->transitions.end()) continue;
      Edge e;
      e.src = static_cast<int>(s);
      e.outcome = n.rows[r];
      e.port = static_cast<int>(r);
      if (state_node.count(t->second)) {
        e.dst = state_node.at(t->second);
      } else if (terminal_node.count(t->second)) {
        e.dst = terminal_node.at(t->second);
        e.to_failure = t->second != success;
      } else {
        continue;  // unknown target (an unvalidated behaviour): nothing to point at
      }
      const auto k = taken.find({n.name, e.outcome});
      if (k != taken.end()) {
        e.runs = k->second.first;
        e.times = k->second.second;
      }
      const Node& d = nodes[e.dst];
      e.direct = d.col == n.col + 1;
      if (!e.direct) e.lane = d.row > n.row ? d.row : (d.row < n.row ? d.row + 1 : d.row);
      edges.push_back(e);
    }
  }
  // Gap tracks: the vertical runs of the edges leaving column c lie in gap c + 1. Ordered so that horizontal stubs
  // cross as few verticals as possible: upward runs by port ascending, downward runs by port descending, then the
  // direct ones nearest the next column.
  std::map<int, std::vector<int>> gap_edges;
  for (size_t i = 0; i < edges.size(); ++i) gap_edges[nodes[edges[i].src].col + 1].push_back(static_cast<int>(i));
  std::map<int, int> gap_tracks;
  for (auto& [gap, list] : gap_edges) {
    const auto cls = [&](const Edge& e) {
      if (e.direct) return 2;
      const Node& s = nodes[e.src];
      return e.lane <= s.row ? 0 : 1;  // up : down
    };
    std::stable_sort(list.begin(), list.end(), [&](int a, int c) {
      const Edge& ea = edges[a];
      const Edge& ec = edges[c];
      if (cls(ea) != cls(ec)) return cls(ea) < cls(ec);
      if (nodes[ea.src].row != nodes[ec.src].row) return nodes[ea.src].row < nodes[ec.src].row;
      return cls(ea) == 1 ? ea.port > ec.port : ea.port < ec.port;
    });
    for (size_t k = 0; k < list.size(); ++k) edges[list[k]].gap_track = static_cast<int>(k);
    gap_tracks[gap] = static_cast<int>(list.size());
  }
  // Lane tracks: edges bound for the same target through the same lane share one track and one entry slot (a bus);
  // buses whose spans overlap get separate tracks. Spans in half-column units: gap g at 2g, column c at 2c + 1.
  struct Bus {
    int lane, dst, lo, hi, track = 0, slot = 0;
    double order = 0;
  };
  std::vector<Bus> buses;
  std::map<std::pair<int, int>, int> bus_of;  // (lane, dst) -> bus
  for (auto& e : edges) {
    if (e.direct) continue;
    const int gx = 2 * (nodes[e.src].col + 1), tx = 2 * nodes[e.dst].col + 1;
    auto it = bus_of.find({e.lane, e.dst});
    if (it == bus_of.end()) {
      it = bus_of.emplace(std::make_pair(e.lane, e.dst), static_cast<int>(buses.size())).first;
      buses.push_back({e.lane, e.dst, std::min(gx, tx), std::max(gx, tx)});
    }
    Bus& bus = buses[it->second];
    bus.lo = std::min(bus.lo, std::min(gx, tx));
    bus.hi = std::max(bus.hi, std::max(gx, tx));
    bus.order = std::max(bus.order, static_cast<double>(gx));
  }
  std::map<int, int> lane_tracks;
  {
    std::vector<int> order(buses.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int c) {
      return buses[a].lane != buses[c].lane ? buses[a].lane < buses[c].lane
             : buses[a].hi - buses[a].lo != buses[c].hi - buses[c].lo
                 ? buses[a].hi - buses[a].lo < buses[c].hi - buses[c].lo
                 : a < c;
    });
    std::map<int, std::vector<std::vector<std::pair<int, int>>>> used;  // lane -> track -> spans
    for (int i : order) {
      Bus& bus = buses[i];
      auto& tracks = used[bus.lane];
      int k = 0;
      for (;; ++k) {
        if (k == static_cast<int>(tracks.size())) tracks.emplace_back();
        bool clash = false;
        for (const auto& sp : tracks[k]) clash |= !(bus.hi < sp.first || bus.lo > sp.second);
        if (!clash) break;
      }
      tracks[k].push_back({bus.lo, bus.hi});
      bus.track = k;
      lane_tracks[bus.lane] = std::max(lane_tracks[bus.lane], k + 1);
    }
  }
  // Entry slots: on a target's top (buses from the lane above), bottom (lane below) and left side (direct edges),
  // ordered by where they come from so that they do not cross on the way in.
  std::map<std::pair<int, int>, std::vector<int>> side_buses;  // (dst, 0 top | 1 bottom) -> buses
  for (size_t i = 0; i < buses.size(); ++i)
    side_buses[{buses[i].dst, buses[i].lane == nodes[buses[i].dst].row ? 0 : 1}].push_back(static_cast<int>(i));
  std::map<int, int> top_slots, bottom_slots;
  for (auto& [key, list] : side_buses) {
    std::sort(list.begin(), list.end(), [&](int a, int c) { return buses[a].order < buses[c].order; });
    for (size_t k = 0; k < list.size(); ++k) buses[list[k]].slot = static_cast<int>(k);
    (key.second == 0 ? top_slots : bottom_slots)[key.first] = static_cast<int>(list.size());
  }
  std::map<int, std::vector<int>> left_edges;
  for (size_t i = 0; i < edges.size(); ++i)
    if (edges[i].direct) left_edges[edges[i].dst].push_back(static_cast<int>(i));
  for (auto& [dst, list] : left_edges) {
    std::sort(list.begin(), list.end(), [&](int a, int c) {
      const Edge& ea = edges[a];
      const Edge& ec = edges[c];
      return nodes[ea.src].row != nodes[ec.src].row ? nodes[ea.src].row < nodes[ec.src].row : ea.port < ec.port;
    });
    for (size_t k = 0; k < list.size(); ++k) {
      edges[list[k]].slot = static_cast<int>(k);
      edges[list[k]].slots = static_cast<int>(list.size());
    }
  }

  // --- Coordinates.
  std::vector<double> gap_w(n_cols + 1), col_x(n_cols);
  for (int g = 0; g <= n_cols; ++g) gap_w[g] = std::max(kMinGap, 28.0 + kTrack * std::max(0, gap_tracks[g] - 1));
  gap_w[0] = kMargin;
  double x = 0;
  for (int c = 0; c < n_cols; ++c) {
    x += gap_w[c];
    col_x[c] = x;
    x += col_w[c];
  }
  const double width = x + kMargin;
  std::vector<double> row_h(n_rows, 0.0), row_y(n_rows), lane_h(n_rows + 1), lane_y(n_rows + 1);
  for (const auto& n : nodes) row_h[n.row] = std::max(row_h[n.row], n.h);
  for (int l = 0; l <= n_rows; ++l) lane_h[l] = std::max(kMinLane, 20.0 + kTrack * std::max(0, lane_tracks[l] - 1));
  double y = 0;
  for (int r = 0; r <= n_rows; ++r) {
    lane_y[r] = y;
    y += lane_h[r];
    if (r < n_rows) {
      row_y[r] = y;
      y += row_h[r];
    }
  }
  const double legend_h = 26.0;
  const double height = y + legend_h;
  for (auto& n : nodes) {
    n.x = col_x[n.col];
    n.y = row_y[n.row];
  }
  const auto gap_track_x = [&](int gap, int k) {
    const double left = gap == 0 ? 0.0 : col_x[gap - 1] + col_w[gap - 1];
    const double span = kTrack * std::max(0, gap_tracks[gap] - 1);
    return left + (gap_w[gap] - span) / 2.0 + kTrack * k;
  };
  const auto lane_track_y = [&](int lane, int k) {
    const double span = kTrack * std::max(0, lane_tracks[lane] - 1);
    return lane_y[lane] + (lane_h[lane] - span) / 2.0 + kTrack * k;
  };
  const auto port_y = [&](const Node& n, int r) { return n.y + n.header + kRow * r + kRow * 0.5 + 2.0; };

  // --- Drawing.
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"behaviour-diagram\" width=\"" << Num(width)
    << "\" height=\"" << Num(height) << "\" viewBox=\"0 0 " << Num(width) << " " << Num(height)
    << "\" style=\"max-width:100%;height:auto\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
  o << "<defs>";
  for (const auto& [id, colour] : std::vector<std::pair<std::string, std::string>>{
           {"ink", kInk}, {"red", kRed}, {"grey", kGrey}}) {
    o << "<marker id=\"arrow-" << id << "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
      << "markerHeight=\"7\" markerUnits=\"userSpaceOnUse\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\""
      << colour << "\"/></marker>";
  }
  o << "</defs>\n";

  // Edges, the never-taken ones underneath and the busiest on top.
  int max_runs = 1;
  for (const auto& e : edges) max_runs = std::max(max_runs, e.runs);
  std::vector<int> draw(edges.size());
  for (size_t i = 0; i < draw.size(); ++i) draw[i] = static_cast<int>(i);
  std::stable_sort(draw.begin(), draw.end(), [&](int a, int c) { return edges[a].runs < edges[c].runs; });
  for (int i : draw) {
    const Edge& e = edges[i];
    const Node& s = nodes[e.src];
    const Node& d = nodes[e.dst];
    const double x0 = s.x + s.w, y0 = port_y(s, e.port);
    const double gx = gap_track_x(s.col + 1, e.gap_track);
    std::ostringstream path;
    path << "M" << Num(x0) << "," << Num(y0) << " H" << Num(gx);
    if (e.direct) {
      // Straight across when the port is level with the target and nothing else enters its side.
      const bool level = e.slots == 1 && y0 > d.y + 8.0 && y0 < d.y + d.h - 8.0;
      const double ey = level ? y0 : d.y + d.h * (e.slot + 1) / (e.slots + 1);
      path << " V" << Num(ey) << " H" << Num(d.x);
    } else {
      const Bus& bus = buses[bus_of.at({e.lane, e.dst})];
      const bool top = e.lane == d.row;
      const int slots = top ? top_slots[e.dst] : bottom_slots[e.dst];
      // Top entries over the left part of the side, bottom ones over the right: an edge down into a box and one
      // up out of the box below it never meet in one vertical line.
      const double sx = d.x + d.w * ((top ? 0.08 : 0.42) + 0.5 * (bus.slot + 1) / (slots + 1));
      const double ly = lane_track_y(e.lane, bus.track);
      path << " V" << Num(ly) << " H" << Num(sx) << " V" << Num(top ? d.y : d.y + d.h);
    }
    const bool used = e.runs > 0;
    const std::string colour = !used ? kGrey : e.to_failure ? kRed : kInk;
    const std::string id = !used ? "grey" : e.to_failure ? "red" : "ink";
    const double sw = used ? 1.4 + 2.6 * e.runs / max_runs : 1.0;
    o << "<path class=\"transition\" data-from=\"" << Esc(s.name) << "\" data-outcome=\"" << Esc(e.outcome)
      << "\" data-runs=\"" << e.runs << "\" d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-width=\"" << Num(sw) << "\" stroke-linejoin=\"round\"" << (used ? "" : " stroke-dasharray=\"4 3\"")
      << " marker-end=\"url(#arrow-" << id << ")\"><title>" << Esc(s.name) << " --" << Esc(e.outcome) << "--&gt; "
      << Esc(d.name) << ": " << e.runs << " runs, " << e.times << " times</title></path>\n";
  }

  // Boxes.
  for (const auto& n : nodes) {
    if (n.terminal) {
      const bool ok = n.name == success;
      const std::string colour = ok ? "#2e7d32" : kRed;
      o << "<g class=\"outcome\" data-name=\"" << Esc(n.name) << "\" data-runs=\"" << n.runs << "\">";
      o << "<rect x=\"" << Num(n.x) << "\" y=\"" << Num(n.y) << "\" width=\"" << Num(n.w) << "\" height=\""
        << Num(n.h) << "\" rx=\"20\" fill=\"" << (ok ? "#e8f5e9" : "#ffebee") << "\" stroke=\"" << colour
        << "\" stroke-width=\"2\"/>";
      o << "<text x=\"" << Num(n.x + n.w / 2) << "\" y=\"" << Num(n.y + 19) << "\" text-anchor=\"middle\" "
        << "font-size=\"13\" font-weight=\"bold\" fill=\"" << colour << "\">" << Esc(n.name) << "</text>";
      o << "<text x=\"" << Num(n.x + n.w / 2) << "\" y=\"" << Num(n.y + 35) << "\" text-anchor=\"middle\" "
        << "font-size=\"11\" fill=\"#333\">" << n.runs << (n.runs == 1 ? " run" : " runs") << "</text>";
      if (n.exhausted + n.foreign > 0) {
        std::string note;
        if (n.exhausted) note += std::to_string(n.exhausted) + " exhausted";
        if (n.foreign) note += (note.empty() ? "" : ", ") + std::to_string(n.foreign) + " foreign outcome";
        o << "<text x=\"" << Num(n.x + n.w / 2) << "\" y=\"" << Num(n.y + 50) << "\" text-anchor=\"middle\" "
          << "font-size=\"10\" fill=\"" << kRed << "\">" << Esc(note) << "</text>";
      }
      o << "</g>\n";
      continue;
    }
    o << "<g class=\"state\" data-name=\"" << Esc(n.name) << "\" data-runs=\"" << n.runs << "\" data-entries=\""
      << n.entries << "\" data-failed=\"" << n.failed << "\">";
    o << "<rect x=\"" << Num(n.x) << "\" y=\"" << Num(n.y) << "\" width=\"" << Num(n.w) << "\" height=\"" << Num(n.h)
      << "\" rx=\"5\" fill=\"#fbfcfe\" stroke=\"" << (n.failed ? kRed : "#445") << "\" stroke-width=\""
      << (n.failed ? "2" : "1.2") << "\"/>";
    const double tx = n.x + 8;
    o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(n.y + 17) << "\" font-size=\"13\" font-weight=\"bold\" "
      << "fill=\"#111\">" << Esc(n.name) << "</text>";
    o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(n.y + 31) << "\" font-size=\"10\" fill=\"#666\">"
      << Esc(n.skill_line) << "</text>";
    const double extra = n.header - kHeader;
    if (!n.params_line.empty()) {
      o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(n.y + 44) << "\" font-size=\"10\" fill=\"#666\">"
        << Esc(n.params_line) << "</text>";
    }
    o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(n.y + extra + 45) << "\" font-size=\"11\" fill=\"#333\">"
      << n.runs << (n.runs == 1 ? " run, " : " runs, ") << n.entries << (n.entries == 1 ? " entry" : " entries")
      << "</text>";
    o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(n.y + extra + 58) << "\" font-size=\"11\""
      << (n.failed ? std::string(" font-weight=\"bold\" fill=\"") + kRed + "\"" : std::string(" fill=\"#999\""))
      << ">failed here: " << n.failed
      << (n.exhausted ? " (" + std::to_string(n.exhausted) + " exhausted)" : std::string()) << "</text>";
    o << "<line x1=\"" << Num(n.x) << "\" x2=\"" << Num(n.x + n.w) << "\" y1=\"" << Num(n.y + n.header) << "\" y2=\""
      << Num(n.y + n.header) << "\" stroke=\"#ccd\"/>";
    for (size_t r = 0; r < n.rows.size(); ++r) {
      const std::string& outcome = n.rows[r];
      const auto t = n.state->transitions.find(outcome);
      const double py = port_y(n, static_cast<int>(r));
      std::string count, colour;
      if (t == n.state->transitions.end()) {
        int times = 0;
        for (const auto& tr : traces)
          for (const auto& st : tr.steps) times += st.state == n.name && st.outcome == outcome;
        count = std::to_string(times) + " (foreign)";
        colour = kRed;
      } else {
        const auto k = taken.find({n.name, outcome});
        const int runs = k == taken.end() ? 0 : k->second.first;
        const int times = k == taken.end() ? 0 : k->second.second;
        count = std::to_string(runs) + (times > runs ? " (" + std::to_string(times) + "\u00d7)" : "");
        const bool failure = terminal_node.count(t->second) && t->second != success;
        colour = runs == 0 ? "#999" : failure ? kRed : "#222";
      }
      o << "<text x=\"" << Num(tx) << "\" y=\"" << Num(py + 4) << "\" font-size=\"11\" fill=\"" << colour << "\">"
        << Esc(outcome) << "</text>";
      o << "<text class=\"count\" x=\"" << Num(n.x + n.w - 9) << "\" y=\"" << Num(py + 4)
        << "\" font-size=\"11\" text-anchor=\"end\" fill=\"" << colour << "\">" << Esc(count) << "</text>";
      if (t != n.state->transitions.end()) {
        o << "<circle cx=\"" << Num(n.x + n.w) << "\" cy=\"" << Num(py) << "\" r=\"2.5\" fill=\"" << colour << "\"/>";
      }
    }
    o << "</g>\n";
  }
  o << "<text x=\"" << Num(kMargin) << "\" y=\"" << Num(height - 9) << "\" font-size=\"11\" fill=\"#555\">"
    << "Counts: runs of " << traces.size() << " that took each transition (n\u00d7: times in all, retries included); "
    << "dashed grey: no run took it; red: transitions to a failure outcome, and runs that ended failed in a state."
    << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace scenarios
