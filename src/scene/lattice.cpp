#include "impulse/scene/lattice.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "impulse/errors.hpp"
#include "impulse/grid_index.hpp"
#include "impulse/scene/geometry.hpp"

namespace impulse::scene {

namespace {

// Spatial hash of points for "is there a point within distance d of x" queries (d <= cell).
template <int Dim>
class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell) {}
  void insert(const Vec<Dim>& x) { cells_[key(cell_of(x))].push_back(x); }
  bool any_within(const Vec<Dim>& x, double distance) const {
    Cell first = cell_of(x), last = first;
    for (int d = 0; d < Dim; ++d) --first[d], ++last[d];
    Cell c = first;
    do {
      auto it = cells_.find(key(c));
      if (it == cells_.end()) continue;
      for (const auto& y : it->second)
        if ((x - y).squaredNorm() < distance * distance) return true;
    } while (next_index(c, first, last));
    return false;
  }

 private:
  using Cell = std::array<long long, Dim>;
  Cell cell_of(const Vec<Dim>& x) const {
    Cell c;
    for (int d = 0; d < Dim; ++d) c[d] = static_cast<long long>(std::floor(x[d] / cell_));
    return c;
  }
  static long long key(const Cell& c) {
    constexpr long long primes[] = {73856093LL, 19349663LL, 83492791LL};
    long long k = 0;
    for (int d = 0; d < Dim; ++d) k ^= c[d] * primes[d];
    return k;
  }
  double cell_;
  std::unordered_map<long long, std::vector<Vec<Dim>>> cells_;
};

template <int Dim>
double evaluate_finite(const Expression& formula, const Vec<Dim>& x, const std::string& file, const std::string& path) {
  const double value = formula.evaluate(std::span<const double>(x.data(), Dim));
  if (!std::isfinite(value))
    throw InputError(file, path,
                     "the formula \"" + formula.text() + "\" gives " + std::to_string(value) + " at " + coordinates(x));
  return value;
}

template <int Dim>
Vec<Dim> initial_velocity(const FluidRegion<Dim>& region, const Vec<Dim>& x, const std::string& file) {
  Vec<Dim> v = region.velocity;
  for (int d = 0; d < Dim; ++d)
    if (region.velocity_formula[d])
      v[d] = evaluate_finite(*region.velocity_formula[d], x, file, region.json_path + "/velocity/" + std::to_string(d));
  return v;
}

// A tank's boundary layers. Layer k of the floor lies (k + 1/2) dp below its lowest y, over the
// tank's extent widened by the side walls' layers (not along periodic axes, where it spans the
// period); layer k of a side wall lies (k + 1/2) dp outside its face, from the floor up to the
// top of the tank. In 3D the walls facing x reach over the z walls' layers, so each corner
// column is made once.
template <int Dim>
void add_tank_points(const Box<Dim>& tank, int layers, double dp, const std::array<bool, Dim>& periodic,
                     std::vector<Vec<Dim>>& out) {
  constexpr int up = 1;
  std::array<int, Dim> cells{};
  for (int d = 0; d < Dim; ++d) cells[d] = static_cast<int>(std::round((tank.max[d] - tank.min[d]) / dp));
  // Lattice coordinate along `d` of index i, in a range widened by the walls' layers or not.
  auto along = [&](int d, int i, bool widened) {
    return widened ? tank.min[d] - layers * dp + (i + 0.5) * dp : tank.min[d] + (i + 0.5) * dp;
  };
  auto count = [&](int d, bool widened) { return cells[d] + (widened ? 2 * layers : 0); };
  constexpr int other = Dim == 3 ? 2 : -1;  // the horizontal axis besides x, in 3D
  for (int k = 0; k < layers; ++k) {
    const double below = tank.min[up] - (k + 0.5) * dp;
    int rows = 1;  // of the floor along z
    if constexpr (Dim == 3) rows = count(2, !periodic[2]);
    for (int m = 0; m < rows; ++m)
      for (int i = 0; i < count(0, !periodic[0]); ++i) {
        Vec<Dim> x;
        x[0] = along(0, i, !periodic[0]);
        x[up] = below;
        if constexpr (Dim == 3) x[2] = along(2, m, !periodic[2]);
        out.push_back(x);
      }
    for (int j = 0; j < cells[up]; ++j) {
      const double height = along(up, j, false);
      for (int a : {0, other}) {
        if (a < 0 || periodic[a]) continue;
        const int b = a == 0 ? other : 0;  // the face's other horizontal axis (3D)
        const bool widened = b > a && !periodic[b];
        for (int m = 0; m < (b < 0 ? 1 : count(b, widened)); ++m)
          for (const double face : {tank.min[a] - (k + 0.5) * dp, tank.max[a] + (k + 0.5) * dp}) {
            Vec<Dim> x;
            x[a] = face;
            x[up] = height;
            if (b >= 0) x[b] = along(b, m, widened);
            out.push_back(x);
          }
      }
    }
  }
}

// A block's boundary layers: the cell centres of the box divided into round(size / dp) cells per
// axis, those within `layers` cells of a face (all of them when the box is that thin).
template <int Dim>
void add_block_points(const Box<Dim>& block, int layers, double dp, std::vector<Vec<Dim>>& out) {
  std::array<int, Dim> cells{};
  Vec<Dim> spacing;
  for (int d = 0; d < Dim; ++d) {
    cells[d] = std::max(1, static_cast<int>(std::round((block.max[d] - block.min[d]) / dp)));
    spacing[d] = (block.max[d] - block.min[d]) / cells[d];
  }
  std::array<int, Dim> i{}, last{};
  for (int d = 0; d < Dim; ++d) last[d] = cells[d] - 1;
  do {
    bool near_face = false;
    for (int d = 0; d < Dim; ++d) near_face = near_face || i[d] < layers || i[d] >= cells[d] - layers;
    if (near_face) {
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x[d] = block.min[d] + (i[d] + 0.5) * spacing[d];
      out.push_back(x);
    }
  } while (next_index(i, decltype(i){}, last));
}

// Whether x lies inside a wall's solid (a block; in 3D also a closed surface).
template <int Dim>
bool inside_a_wall(const Settings<Dim>& s, const Vec<Dim>& x) {
  for (const auto& wall : s.walls) {
    if (wall.block && wall.block->contains(x)) return true;
    if constexpr (Dim == 3)
      if (wall.solid && wall.solid->contains(x)) return true;
  }
  return false;
}

// A closed surface's layers lie within `layers` dp of its whole surface, also behind faces that
// rest on other walls (a slope's base on a tank's floor), where no fluid comes. Kept: the points
// within (layers + 1) dp of a lattice point of the domain outside every wall (where fluid can
// be). A point within `layers` dp of a face open to the fluid is kept, since the lattice has
// such a point within about dp beyond each point of the face.
std::vector<Vec<3>> reachable_by_fluid(const Settings<3>& s, const std::vector<Vec<3>>& points, int layers) {
  using Index = std::array<long long, 3>;
  const double dp = s.particle_spacing;
  const Vec<3> origin = s.domain.min;
  Index count{};  // lattice points of the domain along each axis
  for (int d = 0; d < 3; ++d)
    count[d] = static_cast<long long>(std::floor((s.domain.max[d] - origin[d]) / dp - 0.5 + 1e-9)) + 1;
  std::unordered_map<long long, bool> open;  // by the point's place in the domain's lattice
  auto is_open = [&](Index i) {
    for (int d = 0; d < 3; ++d) {
      if (s.periodic[d]) i[d] = ((i[d] % count[d]) + count[d]) % count[d];
      if (i[d] < 0 || i[d] >= count[d]) return false;
    }
    const auto [it, added] = open.try_emplace(i[0] + count[0] * (i[1] + count[1] * i[2]), false);
    if (added) {
      Vec<3> x;
      for (int d = 0; d < 3; ++d) x[d] = origin[d] + (static_cast<double>(i[d]) + 0.5) * dp;
      it->second = !inside_a_wall(s, x);
    }
    return it->second;
  };
  const long long reach = layers + 1;  // in spacings
  std::vector<Vec<3>> kept;
  for (const auto& x : points) {
    Index centre, first, last;
    for (int d = 0; d < 3; ++d) {
      centre[d] = std::llround((x[d] - origin[d]) / dp - 0.5);
      first[d] = centre[d] - reach, last[d] = centre[d] + reach;
    }
    Index i = first;
    bool reached = false;
    do {
      long long r2 = 0;
      for (int d = 0; d < 3; ++d) r2 += (i[d] - centre[d]) * (i[d] - centre[d]);
      reached = r2 <= reach * reach && is_open(i);
    } while (!reached && next_index(i, first, last));
    if (reached) kept.push_back(x);
  }
  return kept;
}

// visit(region, p) for each point fluid_points keeps, in its order (x fastest, the last axis
// slowest), until visit returns false.
template <int Dim, class Visit>
void for_each_fluid_point(const Settings<Dim>& s, const std::vector<Vec<Dim>>& walls, Visit&& visit) {
  const double dp = s.particle_spacing;
  PointHash<Dim> near_wall(dp);
  for (const auto& x : walls) near_wall.insert(x);
  for (const auto& body : s.bodies)
    for (const auto& x : bodies::body_points(body.shape, body.layers, dp)) near_wall.insert(x);
  const Vec<Dim> origin = s.domain.min;
  std::array<long long, Dim> stride{};  // of a lattice index in the key of `taken`
  long long size = 1;
  for (int d = 0; d < Dim; ++d) {
    stride[d] = size;
    size *= static_cast<long long>(std::ceil((s.domain.max[d] - origin[d]) / dp)) + 2;
  }
  std::unordered_set<long long> taken;
  const double eps = 1e-9 * dp;
  for (const auto& region : s.fluid) {
    Vec<Dim> lo, hi;
    if (region.box) {
      lo = region.box->min;
      hi = region.box->max;
    } else if (region.surface) {
      if constexpr (Dim == 3) lo = region.surface->lower(), hi = region.surface->upper();
    } else if (region.circle) {
      lo = region.circle->center.array() - region.circle->radius;
      hi = region.circle->center.array() + region.circle->radius;
    } else {
      lo = hi = region.polygon.front();
      for (const auto& v : region.polygon) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    std::array<long long, Dim> first{}, last{};
    bool empty = false;
    for (int d = 0; d < Dim; ++d) {
      first[d] = std::max(0LL, static_cast<long long>(std::ceil((lo[d] - origin[d]) / dp - 0.5 - 1e-9)));
      // The last index whose point lies at most eps beyond hi, by the comparison the points use.
      auto beyond = [&](long long i) { return origin[d] + (i + 0.5) * dp > hi[d] + eps; };
      last[d] = static_cast<long long>(std::floor((hi[d] - origin[d]) / dp - 0.5));
      while (!beyond(last[d] + 1)) ++last[d];
      while (last[d] >= first[d] && beyond(last[d])) --last[d];
      empty = empty || last[d] < first[d];
    }
    if (empty) continue;
    auto index = first;
    do {
      Vec<Dim> p;
      long long key = 0;
      for (int d = 0; d < Dim; ++d) {
        p[d] = origin[d] + (index[d] + 0.5) * dp;
        key += index[d] * stride[d];
      }
      bool keep = ((p.array() >= lo.array() - eps) && (p.array() <= hi.array() + eps)).all();
      if (keep && region.circle) keep = (p - region.circle->center).norm() <= region.circle->radius;
      if constexpr (Dim == 2)
        if (keep && !region.polygon.empty()) keep = point_in_polygon(p, region.polygon);
      if constexpr (Dim == 3)
        if (keep && region.surface) keep = region.surface->contains(p);
      keep = keep && taken.insert(key).second && !near_wall.any_within(p, 0.5 * dp) && !inside_a_wall(s, p);
      for (const auto& body : s.bodies) keep = keep && !bodies::contains(body.shape, p);
      if (keep && !visit(region, p)) return;
    } while (next_index(index, first, last));
  }
}

}  // namespace

template <int Dim>
std::vector<Vec<Dim>> keep_apart(const std::vector<Vec<Dim>>& candidates, double distance) {
  std::vector<Vec<Dim>> points;
  PointHash<Dim> seen(2.0 * distance);
  for (const auto& x : candidates)
    if (!seen.any_within(x, distance)) {
      seen.insert(x);
      points.push_back(x);
    }
  return points;
}

template <int Dim>
std::vector<Vec<Dim>> wall_points(const Settings<Dim>& s) {
  const double dp = s.particle_spacing;
  std::vector<Vec<Dim>> candidates;
  for (const auto& wall : s.walls) {
    if (wall.tank) add_tank_points<Dim>(*wall.tank, wall.layers, dp, s.periodic, candidates);
    if (wall.block) add_block_points<Dim>(*wall.block, wall.layers, dp, candidates);
    if constexpr (Dim == 3)
      if (wall.solid) {  // on the fluid's lattice
        const auto layers =
            reachable_by_fluid(s, wall.solid->lattice_points_within(s.domain.min, dp, wall.layers * dp), wall.layers);
        candidates.insert(candidates.end(), layers.begin(), layers.end());
      }
    if constexpr (Dim == 2)
      for (std::size_t i = 0; i + 1 < wall.polyline.size(); ++i)
        add_layered_segment(wall.polyline[i], wall.polyline[i + 1], wall.solid_on_right, 0, wall.layers, dp,
                            candidates);
  }
  // Where walls meet, layers overlap: keep the first of points closer than dp/2.
  return keep_apart(candidates, 0.5 * dp);
}

template <int Dim>
FluidPoints<Dim> fluid_points(const Settings<Dim>& s, const std::vector<Vec<Dim>>& walls) {
  FluidPoints<Dim> out;
  for_each_fluid_point(s, walls, [&](const FluidRegion<Dim>& region, const Vec<Dim>& p) {
    out.position.push_back(p);
    out.velocity.push_back(initial_velocity(region, p, s.file));
    out.pressure.push_back(region.pressure_formula
                               ? evaluate_finite(*region.pressure_formula, p, s.file, region.json_path + "/pressure")
                               : std::numeric_limits<double>::quiet_NaN());
    return true;
  });
  return out;
}

template <int Dim>
bool any_fluid_point(const Settings<Dim>& s, const std::vector<Vec<Dim>>& walls) {
  bool any = false;
  for_each_fluid_point(s, walls, [&](const FluidRegion<Dim>&, const Vec<Dim>&) {
    any = true;
    return false;
  });
  return any;
}

template std::vector<Vec<2>> keep_apart(const std::vector<Vec<2>>&, double);
template std::vector<Vec<3>> keep_apart(const std::vector<Vec<3>>&, double);
template std::vector<Vec<2>> wall_points(const Settings<2>&);
template std::vector<Vec<3>> wall_points(const Settings<3>&);
template FluidPoints<2> fluid_points(const Settings<2>&, const std::vector<Vec<2>>&);
template FluidPoints<3> fluid_points(const Settings<3>&, const std::vector<Vec<3>>&);
template bool any_fluid_point(const Settings<2>&, const std::vector<Vec<2>>&);
template bool any_fluid_point(const Settings<3>&, const std::vector<Vec<3>>&);

}  // namespace impulse::scene
