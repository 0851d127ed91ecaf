#include "verify/border_measures.h"

#include "mesh/portable_math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace toricut {

namespace {

struct EdgeFaces {
  int32_t a = 0, b = 0;  // a < b
  int32_t f[2] = {-1, -1};
  int32_t count = 0;
};

// The sign with which face f runs the edge a -> b in its stored corner order.
int runSign(const Mesh& m, int32_t f, int32_t a, int32_t b) {
  for (int j = 0; j < 3; ++j)
    if (m.corner(f, j) == a && m.corner(f, (j + 1) % 3) == b) return 1;
  return -1;
}

}  // namespace

BorderMeasures measureBorders(const Mesh& mesh, const std::vector<int32_t>& labels,
                              const std::vector<std::vector<int32_t>>& terminals) {
  BorderMeasures out;
  const int32_t nf = static_cast<int32_t>(std::min(mesh.numTriangles(), labels.size()));
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  auto kept = [&](int32_t f) { return labels[f] != -2; };

  // Edge table of the kept faces.
  std::vector<std::tuple<int32_t, int32_t, int32_t>> half;
  half.reserve(3 * static_cast<size_t>(nf));
  for (int32_t f = 0; f < nf; ++f)
    if (kept(f))
      for (int j = 0; j < 3; ++j) {
        const int32_t u = mesh.corner(f, j), v = mesh.corner(f, (j + 1) % 3);
        half.emplace_back(std::min(u, v), std::max(u, v), f);
      }
  std::sort(half.begin(), half.end());
  std::vector<EdgeFaces> edges;
  for (size_t i = 0; i < half.size();) {
    EdgeFaces e;
    e.a = std::get<0>(half[i]);
    e.b = std::get<1>(half[i]);
    for (; i < half.size() && std::get<0>(half[i]) == e.a && std::get<1>(half[i]) == e.b; ++i) {
      if (e.count < 2) e.f[e.count] = std::get<2>(half[i]);
      ++e.count;
    }
    edges.push_back(e);
  }
  auto findEdge = [&](int32_t u, int32_t v) -> int32_t {
    const int32_t a = std::min(u, v), b = std::max(u, v);
    auto it = std::lower_bound(
        edges.begin(), edges.end(), std::make_pair(a, b),
        [](const EdgeFaces& e, const std::pair<int32_t, int32_t>& k) { return std::make_pair(e.a, e.b) < k; });
    return it != edges.end() && it->a == a && it->b == b ? static_cast<int32_t>(it - edges.begin()) : -1;
  };
  auto length = [&](const EdgeFaces& e) { return norm(mesh.position(e.b) - mesh.position(e.a)); };

  // Bounding box of the used vertices.
  {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    bool any = false;
    for (int32_t f = 0; f < nf; ++f)
      if (kept(f))
        for (int j = 0; j < 3; ++j) {
          const Vec3 p = mesh.position(mesh.corner(f, j));
          for (int k = 0; k < 3; ++k) {
            lo[k] = any ? std::min(lo[k], p[k]) : p[k];
            hi[k] = any ? std::max(hi[k], p[k]) : p[k];
          }
          any = true;
        }
    out.bboxDiagonal = norm(hi - lo);
  }

  // Consistent orientation per face component (BFS across two-face edges),
  // then outward by the sign of each component's enclosed volume.
  std::vector<std::vector<int32_t>> faceEdges(nf);
  for (size_t e = 0; e < edges.size(); ++e)
    if (edges[e].count == 2)
      for (int s = 0; s < 2; ++s) faceEdges[edges[e].f[s]].push_back(static_cast<int32_t>(e));
  std::vector<int8_t> sigma(nf, 0);
  for (int32_t root = 0; root < nf; ++root) {
    if (!kept(root) || sigma[root]) continue;
    std::vector<int32_t> comp{root};
    sigma[root] = 1;
    for (size_t q = 0; q < comp.size(); ++q) {
      const int32_t f = comp[q];
      for (int32_t e : faceEdges[f]) {
        const EdgeFaces& ed = edges[e];
        const int32_t g = ed.f[0] == f ? ed.f[1] : ed.f[0];
        if (sigma[g]) continue;
        // Consistent: the two faces run the edge in opposite directions.
        sigma[g] = static_cast<int8_t>(-runSign(mesh, f, ed.a, ed.b) * sigma[f] * runSign(mesh, g, ed.a, ed.b));
        comp.push_back(g);
      }
    }
    double volume = 0;
    for (int32_t f : comp)
      volume += sigma[f] * dot(mesh.position(mesh.corner(f, 0)),
                               cross(mesh.position(mesh.corner(f, 1)), mesh.position(mesh.corner(f, 2))));
    if (volume < 0)
      for (int32_t f : comp) sigma[f] = static_cast<int8_t>(-sigma[f]);
  }
  auto normal = [&](int32_t f) {
    const Vec3 p = mesh.position(mesh.corner(f, 0));
    return normalized(static_cast<double>(sigma[f]) *
                      cross(mesh.position(mesh.corner(f, 1)) - p, mesh.position(mesh.corner(f, 2)) - p));
  };

  // Part areas.
  int32_t maxLabel = -1;
  for (int32_t f = 0; f < nf; ++f) maxLabel = std::max(maxLabel, labels[f]);
  std::vector<double> area(maxLabel + 1, 0.0);
  std::vector<uint8_t> present(maxLabel + 1, 0);
  for (int32_t f = 0; f < nf; ++f)
    if (labels[f] >= 0) {
      const Vec3 p = mesh.position(mesh.corner(f, 0));
      area[labels[f]] += 0.5 * norm(cross(mesh.position(mesh.corner(f, 1)) - p, mesh.position(mesh.corner(f, 2)) - p));
      present[labels[f]] = 1;
    }
  {
    double total = 0, largest = 0;
    int32_t parts = 0;
    for (int32_t p = 0; p <= maxLabel; ++p)
      if (present[p]) total += area[p], largest = std::max(largest, area[p]), ++parts;
    out.largestPartAreaRatio = parts && total > 0 ? largest / (total / parts) : 0;
  }

  // Border edges, their length and the concave creases among them.
  std::vector<int32_t> border;
  const double creaseCos = std::cos(kCreaseAngleDegrees * 3.14159265358979323846 / 180.0);
  double creaseLength = 0;
  for (size_t e = 0; e < edges.size(); ++e) {
    const EdgeFaces& ed = edges[e];
    if (ed.count != 2) continue;
    const int32_t la = labels[ed.f[0]], lb = labels[ed.f[1]];
    if (la < 0 || lb < 0 || la == lb) continue;
    border.push_back(static_cast<int32_t>(e));
    const double l = length(ed);
    out.borderLength += l;
    const Vec3 n0 = normal(ed.f[0]), n1 = normal(ed.f[1]);
    int32_t w1 = -1;
    for (int j = 0; j < 3; ++j)
      if (mesh.corner(ed.f[1], j) != ed.a && mesh.corner(ed.f[1], j) != ed.b) w1 = mesh.corner(ed.f[1], j);
    const bool concave = w1 >= 0 && dot(n0, mesh.position(w1) - mesh.position(ed.a)) > 0;
    if (concave && dot(n0, n1) < creaseCos) creaseLength += l;
  }
  out.borderEdges = static_cast<int32_t>(border.size());

  // Turns at the border vertices where two parts meet (docs/algorithm.md §6.9).
  {
    std::vector<std::array<int32_t, 2>> next(nv, {-1, -1});
    std::vector<int32_t> degree(nv, 0);
    for (int32_t e : border)
      for (int s = 0; s < 2; ++s) {
        const int32_t v = s ? edges[e].b : edges[e].a, o = s ? edges[e].a : edges[e].b;
        if (degree[v] < 2) next[v][degree[v]] = o;
        ++degree[v];
      }
    std::vector<Vec3> vn(nv, Vec3{0, 0, 0});
    // Distinct labels round each candidate vertex (up to 3: more means a junction).
    std::vector<std::array<int32_t, 3>> seen(nv, {-3, -3, -3});
    std::vector<int32_t> numLabels(nv, 0);
    for (int32_t f = 0; f < nf; ++f) {
      if (!kept(f)) continue;
      const Vec3 p = mesh.position(mesh.corner(f, 0));
      const Vec3 n = static_cast<double>(sigma[f]) *
                     cross(mesh.position(mesh.corner(f, 1)) - p, mesh.position(mesh.corner(f, 2)) - p);
      for (int j = 0; j < 3; ++j) {
        const int32_t v = mesh.corner(f, j);
        if (degree[v] != 2) continue;
        vn[v] = vn[v] + n;
        const int32_t l = labels[f];
        if (std::find(seen[v].begin(), seen[v].begin() + std::min(numLabels[v], 3), l) !=
            seen[v].begin() + std::min(numLabels[v], 3))
          continue;
        if (numLabels[v] < 3) seen[v][numLabels[v]] = l;
        ++numLabels[v];
      }
    }
    std::vector<double> turns;
    for (int32_t v = 0; v < nv; ++v) {
      if (degree[v] != 2 || numLabels[v] != 2 || seen[v][0] < 0 || seen[v][1] < 0) continue;
      const Vec3 n = normalized(vn[v]);
      const Vec3 d1 = mesh.position(v) - mesh.position(next[v][0]);
      const Vec3 d2 = mesh.position(next[v][1]) - mesh.position(v);
      const Vec3 t1 = d1 - dot(d1, n) * n, t2 = d2 - dot(d2, n) * n;
      if (!(norm(t1) > 0) || !(norm(t2) > 0)) continue;
      // portableAtan2: libm's atan2 differs in the last bit between the native and WASM builds.
      turns.push_back(portableAtan2(norm(cross(t1, t2)), dot(t1, t2)) * 180.0 / 3.14159265358979323846);
    }
    out.turnVertices = static_cast<int32_t>(turns.size());
    if (!turns.empty()) {
      std::sort(turns.begin(), turns.end());
      double sum = 0;
      int32_t sharp = 0;
      for (double a : turns) sum += a, sharp += a > kSharpTurnDegrees;
      out.turnMeanDegrees = sum / turns.size();
      const size_t rank = static_cast<size_t>(std::ceil(0.95 * turns.size()));
      out.turnP95Degrees = turns[std::max<size_t>(1, rank) - 1];
      out.turnMaxDegrees = turns.back();
      out.sharpTurnFraction = static_cast<double>(sharp) / turns.size();
    }
  }
  out.creaseFraction = out.borderLength > 0 ? creaseLength / out.borderLength : 0;

  // The part of each terminal: the label of the faces along its edges.
  std::vector<int32_t> terminalOf(maxLabel + 1, -1);
  for (size_t t = 0; t < terminals.size(); ++t) {
    const auto& loop = terminals[t];
    int32_t part = -1;
    for (size_t j = 0; j < loop.size() && part < 0; ++j) {
      const int32_t e = findEdge(loop[j], loop[(j + 1) % loop.size()]);
      if (e < 0 || edges[e].count < 1) continue;
      const int32_t l0 = labels[edges[e].f[0]];
      if (l0 >= 0 && (edges[e].count < 2 || labels[edges[e].f[1]] == l0)) part = l0;
    }
    if (part >= 0 && terminalOf[part] < 0) terminalOf[part] = static_cast<int32_t>(t);
  }

  // Vertex graph (CSR) for the Dijkstra runs.
  std::vector<int32_t> start(nv + 1, 0), adj;
  std::vector<double> w;
  for (const EdgeFaces& e : edges) ++start[e.a + 1], ++start[e.b + 1];
  for (int32_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  adj.resize(start[nv]);
  w.resize(start[nv]);
  {
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (const EdgeFaces& e : edges) {
      const double l = length(e);
      adj[fill[e.a]] = e.b, w[fill[e.a]++] = l;
      adj[fill[e.b]] = e.a, w[fill[e.b]++] = l;
    }
  }

  // Per part: distance from its terminal to the vertices of its border edges
  // (Dijkstra stops once they are all settled).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::pair<int32_t, double>>> partDist(maxLabel + 1);  // (vertex, d) of its border vertices
  std::vector<double> d(nv, inf);
  std::vector<uint8_t> want(nv, 0);
  std::vector<int32_t> touched;
  for (int32_t p = 0; p <= maxLabel; ++p) {
    if (terminalOf[p] < 0) continue;
    int32_t remaining = 0;
    std::vector<int32_t> targets;
    for (int32_t e : border)
      if (labels[edges[e].f[0]] == p || labels[edges[e].f[1]] == p)
        for (int32_t v : {edges[e].a, edges[e].b})
          if (!want[v]) want[v] = 1, targets.push_back(v), ++remaining;
    using Item = std::pair<double, int32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (int32_t v : terminals[terminalOf[p]])
      if (v >= 0 && v < nv && d[v] > 0) d[v] = 0, touched.push_back(v), heap.push({0.0, v});
    while (!heap.empty() && remaining > 0) {
      const auto [dv, v] = heap.top();
      heap.pop();
      if (dv > d[v]) continue;
      if (want[v] == 1) want[v] = 2, --remaining;
      for (int32_t k = start[v]; k < start[v + 1]; ++k)
        if (dv + w[k] < d[adj[k]]) {
          if (d[adj[k]] == inf) touched.push_back(adj[k]);
          d[adj[k]] = dv + w[k];
          heap.push({d[adj[k]], adj[k]});
        }
    }
    for (int32_t v : targets) partDist[p].emplace_back(v, want[v] == 2 ? d[v] : inf), want[v] = 0;
    std::sort(partDist[p].begin(), partDist[p].end());
    for (int32_t v : touched) d[v] = inf;
    touched.clear();
  }
  auto distTo = [&](int32_t p, int32_t v) {
    const auto& list = partDist[p];
    auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(v, -inf));
    return it != list.end() && it->first == v ? it->second : inf;
  };
  double sum = 0, weight = 0;
  for (int32_t e : border) {
    const EdgeFaces& ed = edges[e];
    const int32_t pa = labels[ed.f[0]], pb = labels[ed.f[1]];
    if (terminalOf[pa] < 0 || terminalOf[pb] < 0) continue;
    const double l = length(ed);
    const double da = 0.5 * l + std::min(distTo(pa, ed.a), distTo(pa, ed.b));
    const double db = 0.5 * l + std::min(distTo(pb, ed.a), distTo(pb, ed.b));
    if (!std::isfinite(da) || !std::isfinite(db)) continue;
    const double hi = std::max(da, db);
    sum += l * (hi > 0 ? std::min(da, db) / hi : 1.0);
    weight += l;
  }
  out.balance = weight > 0 ? sum / weight : 0;
  return out;
}

}  // namespace toricut
