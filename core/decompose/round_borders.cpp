#include "decompose/round_borders.h"

#include <algorithm>
#include <optional>
#include <unordered_map>
#include <utility>

#include "mesh/halfedges.h"
#include "topology/face_topology.h"
#include "topology/prepare.h"

namespace toricut {

namespace {

// How much longer the border at a triangle may get when giveWhole gives the
// triangle to one part: on CAD exports a border that crosses a sliver would
// otherwise be traded for its long edge (docs/history.md, "Shared triangles
// given whole": 1.2, 1.5, 2 and no bound measured; 1.5 keeps every border
// measured shorter than before and takes back the most).
constexpr double kBorderGrowth = 1.5;

// Face visits per triangle of the mesh that giveWhole may spend on its counts
// (each counts a whole part). zav_big (g91) finishes in 19.3M visits, 1.0 s,
// within 256 per triangle; with 64 it stopped at 1,271 shared triangles left
// instead of 970 (docs/history.md, "Shared triangles given whole").
constexpr size_t kGiveWholeVisits = 256;

// The area of each part's pieces of p, as (area, part) in increasing order;
// owner[f] names the part of piece f (pieces with owner < 0 are left out).
std::vector<std::pair<double, int32_t>> sharesOf(const Mesh& m, const LevelPieces& p,
                                                 const std::vector<int32_t>& owner) {
  std::vector<std::pair<double, int32_t>> share;
  for (int32_t f = p.first; f < p.end; ++f) {
    if (owner[f] < 0) continue;
    const Vec3 a = m.position(m.corner(f, 0)), b = m.position(m.corner(f, 1)), c = m.position(m.corner(f, 2));
    auto it = std::find_if(share.begin(), share.end(), [&](const auto& e) { return e.second == owner[f]; });
    if (it == share.end()) share.emplace_back(0.0, owner[f]), it = share.end() - 1;
    it->first += norm(cross(b - a, c - a));
  }
  std::sort(share.begin(), share.end());
  return share;
}

// Whether all pieces of p have one label.
bool oneLabel(const LevelPieces& p, const std::vector<int32_t>& labels) {
  for (int32_t f = p.first; f < p.end; ++f)
    if (labels[f] != labels[p.first]) return false;
  return true;
}

// The parts' topology as the certificate counts it (docs/algorithm.md §7.3):
// on the prepared (manifold) copy of the level's mesh, built once per rounding
// for the witnesses and giveWhole. Not to be moved once built (the analyser
// holds the context).
struct PartCounts {
  PreparedMesh prep;
  Halfedges he;
  FaceTopologyContext ctx;
  std::optional<FaceSetAnalyzer> analyzer;  // empty if m could not be prepared
};

void buildPartCounts(const Mesh& m, PartCounts& pc) {
  if (!prepareForDecomposition(m, pc.prep).ok() || !buildHalfedges(pc.prep.mesh, pc.he).ok()) return;
  buildFaceTopologyContext(pc.prep.mesh, pc.he, pc.ctx);
  pc.analyzer.emplace(pc.ctx);
}

// Per face of m, its neighbours across edges (all faces at an edge with more than two).
std::vector<std::vector<int32_t>> faceNeighbours(const Mesh& m) {
  std::vector<std::pair<uint64_t, int32_t>> sides;
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f)
    for (int c = 0; c < 3; ++c) sides.emplace_back(edgeKey(m.corner(f, c), m.corner(f, (c + 1) % 3)), f);
  std::sort(sides.begin(), sides.end());
  std::vector<std::vector<int32_t>> out(m.numTriangles());
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].first == sides[i].first) ++j;
    for (size_t a = i; a < j; ++a)
      for (size_t b = i; b < j; ++b)
        if (a != b && sides[a].second != sides[b].second) out[sides[a].second].push_back(sides[b].second);
    i = j;
  }
  return out;
}

// Per face, whether it lies apart from its part's seed: in a component of its
// label's faces (connected across edges) that holds no face of the seed (the
// largest component, for a part without one). False if there is no such face.
bool apartFromSeed(const std::vector<std::vector<int32_t>>& next, const std::vector<int32_t>& labels,
                   const std::vector<int32_t>& seedOf, std::vector<int32_t>& component, std::vector<uint8_t>& apart) {
  int32_t maxLabel = -1;
  for (int32_t l : labels) maxLabel = std::max(maxLabel, l);
  std::vector<int32_t> size, home(maxLabel + 1, -1), queue;  // per component; per label: the component kept
  component.assign(labels.size(), -1);
  for (size_t f0 = 0; f0 < labels.size(); ++f0) {
    if (component[f0] >= 0 || labels[f0] < 0) continue;
    const int32_t c = static_cast<int32_t>(size.size()), l = labels[f0];
    bool seeded = false;
    component[f0] = c;
    queue.assign(1, static_cast<int32_t>(f0));
    for (size_t q = 0; q < queue.size(); ++q) {
      seeded = seeded || seedOf[queue[q]] == l;
      for (int32_t g : next[queue[q]])
        if (component[g] < 0 && labels[g] == l) {
          component[g] = c;
          queue.push_back(g);
        }
    }
    size.push_back(static_cast<int32_t>(queue.size()) + (seeded ? 1 << 30 : 0));
    if (home[l] < 0 || size[c] > size[home[l]]) home[l] = c;
  }
  apart.assign(labels.size(), 0);
  bool any = false;
  for (size_t f = 0; f < labels.size(); ++f)
    if (labels[f] >= 0 && component[f] != home[labels[f]]) {
      apart[f] = 1;
      any = true;
    }
  return any;
}

// Per face of r.mesh, the part whose witness holds it (-1 none): a face set of
// genus >= 1 inside each part, which the seed lemma (docs/algorithm.md §6.0)
// needs in place of the seed, as thin as the count allows. It starts as the
// part's faces outside the level's triangles shared with another part, plus
// its seed's (r.seedOf: the seed, or the witness of the finer level). A part
// whose faces outside shared triangles have genus >= 1 needs no more; the
// others give up their seed's pieces in a shared triangle, the part with the
// least area there first, while their witness keeps genus >= 1.
std::vector<int32_t> witnesses(const DecomposeResult& r, const std::vector<LevelPieces>& pieces, PartCounts& pc) {
  const Mesh& m = r.mesh;
  std::vector<int32_t> out(m.numTriangles(), -1);  // a seed face counts only while its part holds it
  for (size_t f = 0; f < out.size(); ++f)
    if (r.labels[f] >= 0 && r.seedOf[f] == r.labels[f]) out[f] = r.labels[f];
  if (!pc.analyzer) return out;
  const PreparedMesh& prep = pc.prep;
  FaceSetAnalyzer& analyzer = *pc.analyzer;
  int32_t parts = 0;
  for (int32_t l : r.labels) parts = std::max(parts, l + 1);
  for (const LevelPieces& p : pieces)
    for (int32_t f = p.first; f < p.end; ++f) {
      const int32_t l = r.labels[f];
      if (l >= 0 && (p.uniform || r.seedOf[f] == l)) out[f] = l;
    }
  std::vector<std::vector<int32_t>> faces(parts);  // per part: the prepared faces of its witness
  for (int32_t f = 0; f < static_cast<int32_t>(prep.mesh.numTriangles()); ++f) {
    const int32_t t = prep.inputTriangle[f];
    if (out[t] >= 0) faces[out[t]].push_back(f);
  }
  // Whether part l's witness, less the faces t with drop(t), has genus >= 1.
  size_t work = 0;
  auto keepsGenus = [&](int32_t l, auto&& drop) {
    std::vector<int32_t> rest;
    for (int32_t f : faces[l])
      if (out[prep.inputTriangle[f]] == l && !drop(prep.inputTriangle[f])) rest.push_back(f);
    work += rest.size();
    int32_t genus = 0;
    const auto in = [&](int32_t f) { return out[prep.inputTriangle[f]] == l && !drop(prep.inputTriangle[f]); };
    for (const PartTopology& c : analyzer.analyze(rest, in).components) genus += c.genus();
    return genus >= 1;
  };
  std::vector<uint8_t> thin(parts, 0);  // witness outside every shared triangle
  std::vector<const LevelPieces*> pieceOf(m.numTriangles(), nullptr);
  for (const LevelPieces& p : pieces)
    for (int32_t f = p.first; f < p.end; ++f) pieceOf[f] = &p;
  for (int32_t l = 0; l < parts; ++l)
    if (keepsGenus(l, [&](int32_t t) { return !pieceOf[t]->uniform; })) thin[l] = 1;
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f)
    if (out[f] >= 0 && thin[out[f]] && !pieceOf[f]->uniform) out[f] = -1;
  // Shared triangles that hold the witnesses of two parts: the smaller shares
  // give way where they can. Per part, all of its such triangles are tried at
  // once, then each half in turn (the genus only drops as faces go).
  std::vector<std::vector<int32_t>> yield(parts);  // per part: the level's triangles it would give up
  for (int32_t t = 0; t < static_cast<int32_t>(pieces.size()); ++t) {
    if (pieces[t].uniform) continue;
    const auto share = sharesOf(m, pieces[t], out);  // of the witnesses in it
    for (size_t k = 0; k + 1 < share.size(); ++k) yield[share[k].second].push_back(t);
  }
  const size_t budget = 64 * m.numTriangles();  // face visits: the counts stay linear in the mesh
  std::vector<uint8_t> trial(m.numTriangles(), 0);
  auto giveWay = [&](const std::vector<std::vector<int32_t>>& offered) {
    for (int32_t l = 0; l < parts; ++l) {
      std::vector<std::pair<size_t, size_t>> ranges{{0, offered[l].size()}};  // of offered[l], to try
      while (!ranges.empty() && work <= budget) {
        const auto [lo, hi] = ranges.back();
        ranges.pop_back();
        if (lo == hi) continue;
        for (size_t i = lo; i < hi; ++i)
          for (int32_t f = pieces[offered[l][i]].first; f < pieces[offered[l][i]].end; ++f) trial[f] = 1;
        const bool gives = keepsGenus(l, [&](int32_t t) { return trial[t] != 0; });
        for (size_t i = lo; i < hi; ++i)
          for (int32_t f = pieces[offered[l][i]].first; f < pieces[offered[l][i]].end; ++f) {
            trial[f] = 0;
            if (gives && out[f] == l) out[f] = -1;
          }
        if (!gives && hi - lo > 1) {
          const size_t mid = (lo + hi) / 2;
          ranges.push_back({mid, hi});
          ranges.push_back({lo, mid});
        }
      }
    }
  };
  giveWay(yield);
  // Where a smaller share could not give way, the largest may: the triangles
  // that still hold the witnesses of two parts are offered by the part with
  // the largest share there, which the first round did not ask.
  std::vector<std::vector<int32_t>> largest(parts);
  for (int32_t t = 0; t < static_cast<int32_t>(pieces.size()); ++t) {
    if (pieces[t].uniform) continue;
    const auto share = sharesOf(m, pieces[t], out);
    if (share.size() >= 2) largest[share.back().second].push_back(t);
  }
  giveWay(largest);
  return out;
}

// The parts as giveWhole changes them: per part its prepared faces, per
// triangle of the level's mesh its prepared faces, and the face visits spent.
struct Holdings {
  const PreparedMesh& prep;
  const Halfedges& he;
  FaceSetAnalyzer& analyzer;
  std::vector<int32_t>& labels;
  std::vector<std::vector<int32_t>> members, preparedOf;
  size_t work = 0;
};

// Whether part l, with the pieces of p given to `to`, is one piece of genus 1.
bool torusWith(Holdings& h, int32_t l, const LevelPieces& p, int32_t to) {
  std::vector<int32_t> faces;
  auto in = [&](int32_t f) {
    const int32_t t = h.prep.inputTriangle[f];
    return t >= p.first && t < p.end ? to == l : h.labels[t] == l;
  };
  for (int32_t f : h.members[l])
    if (in(f)) faces.push_back(f);
  if (to == l)
    for (int32_t t = p.first; t < p.end; ++t)
      if (h.labels[t] != l)
        for (int32_t f : h.preparedOf[t]) faces.push_back(f);
  h.work += faces.size();
  if (faces.empty()) return false;
  const FaceSetComponents c = h.analyzer.analyze(faces, in);
  return c.components.size() == 1 && c.components[0].genus() == 1;
}

// The length of the border at the pieces of p, with them given to `to` (-1: as they are).
double borderAt(const Holdings& h, const LevelPieces& p, int32_t to) {
  const Mesh& pm = h.prep.mesh;
  auto labelOf = [&](int32_t f) {
    const int32_t t = h.prep.inputTriangle[f];
    return to >= 0 && t >= p.first && t < p.end ? to : h.labels[t];
  };
  double length = 0;
  for (int32_t t = p.first; t < p.end; ++t)
    for (int32_t f : h.preparedOf[t])
      for (int k = 0; k < 3; ++k) {
        const int32_t e = 3 * f + k, g = h.he.twin[e] < 0 ? -1 : faceOf(h.he.twin[e]);
        const int32_t u = g < 0 ? -1 : h.prep.inputTriangle[g];
        if (g < 0 || (u >= p.first && u < p.end && g < f) || labelOf(f) == labelOf(g)) continue;
        length += norm(pm.position(headVertex(pm, e)) - pm.position(tailVertex(pm, e)));
      }
  return length;
}

// Gives the pieces of p whole to one of their parts, if the counts allow it,
// and marks the parts that changed in `moved`.
bool giveOne(Holdings& h, const Mesh& m, const std::vector<int32_t>& terminalLabel, const LevelPieces& p,
             std::vector<uint8_t>& moved) {
  std::vector<int32_t>& labels = h.labels;
  int32_t terminal = -1;
  bool fits = true;
  for (int32_t f = p.first; f < p.end && fits; ++f) {
    const int32_t l = labels[f], tl = terminalLabel[f];
    fits = l >= 0 && tl != -2 && (tl < 0 || terminal < 0 || terminal == tl);
    if (tl >= 0) terminal = tl;
  }
  if (!fits) return false;
  const auto area = sharesOf(m, p, labels);  // the parts of the pieces
  const double before = borderAt(h, p, -1);
  std::vector<std::pair<double, int32_t>> order;  // (border length after, part): the shortest first
  for (const auto& share : area) order.emplace_back(borderAt(h, p, share.second), share.second);
  std::sort(order.begin(), order.end());
  for (const auto& target : order) {
    const int32_t to = target.second;
    if (target.first > kBorderGrowth * before) break;
    if (terminal >= 0 && to != terminal) continue;
    bool ok = true;  // the parts that give faces up first: they are the ones that may lose their handle
    for (size_t k = 0; k < area.size() && ok; ++k) ok = area[k].second == to || torusWith(h, area[k].second, p, to);
    if (!ok || !torusWith(h, to, p, to)) continue;
    for (int32_t f = p.first; f < p.end; ++f) {
      if (labels[f] == to) continue;
      labels[f] = to;
      h.members[to].insert(h.members[to].end(), h.preparedOf[f].begin(), h.preparedOf[f].end());
    }
    for (const auto& share : area) {  // the parts that gave faces up keep the others
      moved[share.second] = 1;
      if (share.second == to) continue;
      std::vector<int32_t>& list = h.members[share.second];
      list.erase(std::remove_if(list.begin(), list.end(),
                                [&](int32_t f) { return labels[h.prep.inputTriangle[f]] != share.second; }),
                 list.end());
    }
    return true;
  }
  return false;
}

// The level's triangles still shared by parts after the rounding, each given
// whole to one of its parts where a count of the parts' topology (as the
// certificate counts it, docs/algorithm.md §7.3) says that every part stays one
// piece of genus 1: the witnesses are a sufficient condition (§6.0), not a
// necessary one, and a narrow witness keeps a triangle split that its part does
// not need. The part of a terminal through the triangle is the only target
// there; otherwise the part that leaves the shortest border at the triangle's
// pieces, and none where that border is over kBorderGrowth times the one
// there before. Rounds over the shared triangles until none moves. Only on
// the input's own triangles (the last level): a part that gave up faces of
// its witness would have no witness for a coarser level. Counts are bounded
// by kGiveWholeVisits face visits per triangle of the mesh.
void giveWhole(const Mesh& m, const std::vector<int32_t>& terminalLabel, const std::vector<LevelPieces>& pieces,
               PartCounts& pc, std::vector<int32_t>& labels) {
  std::vector<int32_t> shared;
  for (int32_t t = 0; t < static_cast<int32_t>(pieces.size()); ++t)
    if (!oneLabel(pieces[t], labels)) shared.push_back(t);
  if (shared.empty() || !pc.analyzer) return;
  int32_t parts = 0;
  for (int32_t l : labels) parts = std::max(parts, l + 1);
  Holdings h{pc.prep,
             pc.he,
             *pc.analyzer,
             labels,
             std::vector<std::vector<int32_t>>(parts),
             std::vector<std::vector<int32_t>>(m.numTriangles())};
  for (int32_t f = 0; f < static_cast<int32_t>(pc.prep.mesh.numTriangles()); ++f) {
    const int32_t t = pc.prep.inputTriangle[f];
    h.preparedOf[t].push_back(f);
    if (labels[t] >= 0) h.members[labels[t]].push_back(f);
  }
  const size_t budget = kGiveWholeVisits * m.numTriangles();
  // Until nothing moves: a triangle given whole may let another go too. A
  // triangle is tried again only when one of its parts changed since (its
  // counts and its border are otherwise as they were).
  std::vector<uint8_t> changed(parts, 1), moved(parts, 0);
  for (bool any = true; any && h.work <= budget;) {
    any = false;
    std::vector<int32_t> still;
    for (int32_t t : shared) {
      bool retry = false;
      for (int32_t f = pieces[t].first; f < pieces[t].end && !retry; ++f) retry = labels[f] >= 0 && changed[labels[f]];
      if (retry && h.work <= budget && giveOne(h, m, terminalLabel, pieces[t], moved)) any = true;
      else still.push_back(t);
    }
    shared.swap(still);
    changed.swap(moved);
    std::fill(moved.begin(), moved.end(), 0);
  }
}

// Per face, the part of a terminal along one of its edges (-1 none, -2 two).
std::vector<int32_t> terminalLabels(const DecomposeResult& r) {
  const Mesh& m = r.mesh;
  std::vector<int32_t> terminalLabel(m.numTriangles(), -1);
  std::unordered_map<uint64_t, std::vector<int32_t>> facesAt;  // the faces at each edge
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f)
    for (int c = 0; c < 3; ++c) facesAt[edgeKey(m.corner(f, c), m.corner(f, (c + 1) % 3))].push_back(f);
  for (const auto& loop : r.terminals)
    for (size_t k = 0; k < loop.size(); ++k) {
      const auto it = facesAt.find(edgeKey(loop[k], loop[(k + 1) % loop.size()]));
      if (it == facesAt.end()) continue;
      for (int32_t f : it->second)
        terminalLabel[f] = terminalLabel[f] == -1 || terminalLabel[f] == r.labels[f] ? r.labels[f] : -2;
    }
  return terminalLabel;
}

// Each shared triangle of the level given to its target in `labels`: the part
// of the witness or terminal in it (none of another part's), else of a seed
// in it, else the one with most of its area. Returns the triangles given.
std::vector<int32_t> roundToTargets(const DecomposeResult& r, const std::vector<LevelPieces>& pieces,
                                    const std::vector<int32_t>& witness, const std::vector<int32_t>& terminalLabel,
                                    std::vector<int32_t>& labels) {
  const Mesh& m = r.mesh;
  const std::vector<int32_t>& seeds = r.seedOf;
  std::vector<int32_t> rounded;
  for (int32_t t = 0; t < static_cast<int32_t>(pieces.size()); ++t) {
    const LevelPieces& p = pieces[t];
    if (p.uniform || p.end - p.first < 2) continue;
    int32_t seed = -1, terminal = -1, preferred = -1;
    bool fits = true;
    std::vector<std::pair<int32_t, double>> area;  // per label among the pieces
    for (int32_t f = p.first; f < p.end && fits; ++f) {
      const int32_t l = r.labels[f];
      fits = l >= 0 && (witness[f] < 0 || witness[f] == l) && (witness[f] < 0 || seed < 0 || seed == l);
      if (witness[f] >= 0) seed = l;
      if (seeds[f] >= 0) preferred = preferred == -1 || preferred == l ? l : -2;
      const int32_t tl = terminalLabel[f];
      fits = fits && (tl == -1 || (tl >= 0 && (terminal < 0 || terminal == tl)));
      if (tl >= 0) terminal = tl;
      const Vec3 a = m.position(m.corner(f, 0)), b = m.position(m.corner(f, 1)), c = m.position(m.corner(f, 2));
      auto it = std::find_if(area.begin(), area.end(), [&](const auto& e) { return e.first == l; });
      if (it == area.end()) area.emplace_back(l, 0.0), it = area.end() - 1;
      it->second += norm(cross(b - a, c - a));
    }
    if (!fits || (seed >= 0 && terminal >= 0 && seed != terminal)) continue;
    int32_t target = seed >= 0 ? seed : terminal >= 0 ? terminal : preferred;
    if (target < 0)
      target = std::max_element(area.begin(), area.end(), [](const auto& x, const auto& y) {
                 return x.second < y.second;
               })->first;
    if (std::none_of(area.begin(), area.end(), [&](const auto& e) { return e.first == target; })) continue;
    for (int32_t f = p.first; f < p.end; ++f) labels[f] = target;
    rounded.push_back(t);
  }
  return rounded;
}

// Where a change cut a piece of a part off its seed: a piece inside the
// triangles that had several parts goes to a part beside it that had a
// piece of them (it holds no seed, so by the lemma any cell may take it, as
// in core/partition); any other piece undoes the changes at it. Until no
// piece is cut off: false if some still are after 64 rounds (`labels` is then
// not to be used).
bool reattachCutOff(const DecomposeResult& r, const std::vector<LevelPieces>& pieces,
                    const std::vector<int32_t>& witness, const std::vector<int32_t>& rounded,
                    std::vector<int32_t>& labels) {
  const Mesh& m = r.mesh;
  std::vector<int32_t> levelOf(m.numTriangles());
  for (int32_t t = 0; t < static_cast<int32_t>(pieces.size()); ++t)
    for (int32_t f = pieces[t].first; f < pieces[t].end; ++f) levelOf[f] = t;
  const auto next = faceNeighbours(m);
  std::vector<uint8_t> isRounded(pieces.size(), 0), apart;
  for (int32_t t : rounded) isRounded[t] = 1;
  std::vector<int32_t> component;
  bool settled = false;
  for (int step = 0; step < 64 && !settled; ++step) {
    settled = !apartFromSeed(next, labels, witness, component, apart);
    if (settled) break;
    std::vector<std::pair<int32_t, int32_t>> cutOff;  // (component, face) of the faces apart
    for (int32_t f = 0; f < static_cast<int32_t>(labels.size()); ++f)
      if (apart[f]) cutOff.emplace_back(component[f], f);
    std::sort(cutOff.begin(), cutOff.end());
    for (size_t i = 0; i < cutOff.size();) {
      std::vector<int32_t> piece;
      for (const int32_t c = cutOff[i].first; i < cutOff.size() && cutOff[i].first == c; ++i)
        piece.push_back(cutOff[i].second);
      const int32_t f0 = piece[0];
      bool inMixed = true;                              // and holding no face of a witness
      std::vector<std::pair<int32_t, int32_t>> beside;  // labels across its edges, and how often
      for (int32_t f : piece) {
        inMixed = inMixed && !pieces[levelOf[f]].uniform && witness[f] < 0;
        auto hadLabel = [&](int32_t l) {  // a part that had a piece of f's triangle
          for (int32_t h = pieces[levelOf[f]].first; h < pieces[levelOf[f]].end; ++h)
            if (r.labels[h] == l) return true;
          return false;
        };
        for (int32_t g : next[f])
          if (labels[g] >= 0 && labels[g] != labels[f0] && !apart[g] && hadLabel(labels[g])) {
            auto it = std::find_if(beside.begin(), beside.end(), [&](const auto& e) { return e.first == labels[g]; });
            if (it == beside.end()) beside.emplace_back(labels[g], 1);
            else ++it->second;
          }
      }
      if (inMixed && !beside.empty()) {
        const int32_t to = std::max_element(beside.begin(), beside.end(), [](const auto& x, const auto& y) {
                             return x.second < y.second;
                           })->first;
        for (int32_t f : piece) labels[f] = to;
        continue;
      }
      for (int32_t f : piece)
        for (int32_t g : next[f])
          for (int32_t t : {levelOf[f], levelOf[g]})
            if (isRounded[t]) {
              isRounded[t] = 0;
              for (int32_t h = pieces[t].first; h < pieces[t].end; ++h) labels[h] = r.labels[h];
            }
    }
  }
  return settled;
}

// The next level's witnesses, into r.seedOf: each part's seed where it kept
// all of it (the thinnest), else the witness it was checked with here.
void nextWitnesses(const std::vector<int32_t>& labels, const std::vector<int32_t>& seeds,
                   const std::vector<int32_t>& witness, std::vector<int32_t>& seedOf) {
  std::vector<uint8_t> broken(witness.size(), 0);
  for (size_t f = 0; f < labels.size(); ++f)
    if (seeds[f] >= 0 && labels[f] != seeds[f]) broken[seeds[f]] = 1;
  for (size_t f = 0; f < labels.size(); ++f) {
    const int32_t l = labels[f];
    seedOf[f] = l < 0           ? -1
                : broken[l]     ? witness[f]
                : seeds[f] == l ? l
                                : -1;  // (a seed face taken by another part is not its)
  }
}

}  // namespace

// The rounding's steps (docs/algorithm.md §6.6): the witnesses, each shared
// triangle to its target, pieces cut off their part's witness reattached (or
// the changes there undone), on the last level the triangles still shared
// given whole where the counts allow, and the next level's witnesses.
void roundBorders(DecomposeResult& r, std::vector<LevelPieces>& pieces, bool last) {
  const Mesh& m = r.mesh;
  if (r.seedOf.size() != m.numTriangles()) return;
  PartCounts counts;
  buildPartCounts(m, counts);
  const std::vector<int32_t> witness = witnesses(r, pieces, counts);
  const std::vector<int32_t> terminalLabel = terminalLabels(r);
  std::vector<int32_t> labels = r.labels;
  const std::vector<int32_t> rounded = roundToTargets(r, pieces, witness, terminalLabel, labels);
  if (!reattachCutOff(r, pieces, witness, rounded, labels)) return;
  if (last) giveWhole(m, terminalLabel, pieces, counts, labels);
  for (LevelPieces& p : pieces) p.uniform = oneLabel(p, labels);
  const std::vector<int32_t> seeds = r.seedOf;  // the seeds this level started from
  nextWitnesses(labels, seeds, witness, r.seedOf);
  r.labels = std::move(labels);
}

}  // namespace toricut
