// 3D body shapes: a box, a sphere, a cylinder with its axis along z, a closed surface (mesh).
#include <algorithm>
#include <cmath>

#include "impulse/bodies/shape.hpp"
#include "impulse/grid_index.hpp"

namespace impulse::bodies {

namespace {

using Shape3 = Shape<3>;

double half_length(const Shape3& s) { return 0.5 * s.length; }

// Distance across the z axis of the cylinder through the shape's centre.
double radial_distance(const Shape3& s, const Vec<3>& x) { return (x - s.center).head<2>().norm(); }

// Every triangle turned to face away from `inside` (the shapes are convex).
void orient_outward(SurfaceMesh& mesh, const Vec<3>& inside) {
  for (auto& t : mesh.triangles) {
    const Vec<3>& a = mesh.vertices[t[0]];
    const Vec<3> normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    if (normal.dot(a - inside) < 0.0) std::swap(t[1], t[2]);
  }
}

// Around a circle: about one point per dp, at least `minimum`.
int points_around(double radius, double dp, int minimum) {
  return std::max(minimum, static_cast<int>(std::round(2.0 * pi * radius / dp)));
}

}  // namespace

double volume(const Shape3& s) {
  switch (s.type) {
    case Shape3::Type::box:
      return (s.max - s.min).prod();
    case Shape3::Type::sphere:
      return 4.0 / 3.0 * pi * s.radius * s.radius * s.radius;
    case Shape3::Type::cylinder:
      return pi * s.radius * s.radius * s.length;
    case Shape3::Type::mesh:
      return geometry::enclosed_volume(s.surface->mesh());
  }
  return 0.0;
}

Vec<3> centroid(const Shape3& s) {
  switch (s.type) {
    case Shape3::Type::box:
      return 0.5 * (s.min + s.max);
    case Shape3::Type::mesh:
      return geometry::enclosed_centroid(s.surface->mesh());
    default:
      return s.center;
  }
}

Vec<3> inertia_per_mass(const Shape3& s) {
  switch (s.type) {
    case Shape3::Type::box: {
      const Vec<3> a = (s.max - s.min).cwiseAbs2();
      return Vec<3>(a.y() + a.z(), a.x() + a.z(), a.x() + a.y()) / 12.0;
    }
    case Shape3::Type::sphere:
      return Vec<3>::Constant(0.4 * s.radius * s.radius);
    case Shape3::Type::cylinder: {
      const double across = (3.0 * s.radius * s.radius + s.length * s.length) / 12.0;
      return Vec<3>(across, across, 0.5 * s.radius * s.radius);
    }
    case Shape3::Type::mesh:
      return geometry::enclosed_inertia_per_mass(s.surface->mesh()).diagonal();
  }
  return Vec<3>::Zero();
}

bool is_convex(const Shape3& s) {
  if (s.type != Shape3::Type::mesh) return true;
  // Convex: every vertex on the inner side of every triangle's plane (to round-off of the size).
  const auto& mesh = s.surface->mesh();
  const double tolerance = 1e-9 * (s.surface->upper() - s.surface->lower()).norm();
  for (const auto& t : mesh.triangles) {
    const Vec<3>& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec<3> normal = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                              .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                              .normalized();
    for (const auto& v : mesh.vertices)
      if (normal.dot(v - a) > tolerance) return false;
  }
  return true;
}

bool contains(const Shape3& s, const Vec<3>& x) {
  switch (s.type) {
    case Shape3::Type::box:
      return (x.array() >= s.min.array()).all() && (x.array() <= s.max.array()).all();
    case Shape3::Type::sphere:
      return (x - s.center).norm() <= s.radius;
    case Shape3::Type::cylinder:
      return radial_distance(s, x) <= s.radius && std::abs(x.z() - s.center.z()) <= half_length(s);
    case Shape3::Type::mesh:
      return s.surface->contains(x);
  }
  return false;
}

double depth_inside(const Shape3& s, const Vec<3>& x) {
  if (s.type == Shape3::Type::mesh) return std::max(0.0, -s.surface->signed_distance(x));
  if (!contains(s, x)) return 0.0;
  switch (s.type) {
    case Shape3::Type::box:
      return std::min((x - s.min).minCoeff(), (s.max - x).minCoeff());
    case Shape3::Type::sphere:
      return s.radius - (x - s.center).norm();
    case Shape3::Type::cylinder:
      return std::min(s.radius - radial_distance(s, x), half_length(s) - std::abs(x.z() - s.center.z()));
    case Shape3::Type::mesh:
      break;
  }
  return 0.0;
}

double distance_to_surface(const Shape3& s, const Vec<3>& x) {
  if (s.type == Shape3::Type::mesh) return std::abs(s.surface->signed_distance(x));
  if (contains(s, x)) return depth_inside(s, x);
  switch (s.type) {
    case Shape3::Type::box:
      return (s.min - x).cwiseMax(x - s.max).cwiseMax(0.0).norm();
    case Shape3::Type::sphere:
      return (x - s.center).norm() - s.radius;
    case Shape3::Type::cylinder: {
      const double across = std::max(0.0, radial_distance(s, x) - s.radius);
      const double along = std::max(0.0, std::abs(x.z() - s.center.z()) - half_length(s));
      return std::hypot(across, along);
    }
    case Shape3::Type::mesh:
      break;
  }
  return 0.0;
}

SurfaceMesh surface(const Shape3& s, double dp) {
  if (s.type == Shape3::Type::mesh) return s.surface->mesh();
  SurfaceMesh mesh;
  auto& v = mesh.vertices;
  auto& t = mesh.triangles;
  switch (s.type) {
    case Shape3::Type::box: {
      for (int corner = 0; corner < 8; ++corner)
        v.emplace_back(corner & 1 ? s.max.x() : s.min.x(), corner & 2 ? s.max.y() : s.min.y(),
                       corner & 4 ? s.max.z() : s.min.z());
      // Each face: the four corners with one coordinate bit fixed, in cyclic order.
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          const int fixed = side << axis, a = 1 << ((axis + 1) % 3), b = 1 << ((axis + 2) % 3);
          t.push_back({fixed, fixed | a, fixed | a | b});
          t.push_back({fixed, fixed | a | b, fixed | b});
        }
      break;
    }
    case Shape3::Type::sphere: {
      const int around = points_around(s.radius, dp, 24), rings = around / 2;
      v.push_back(s.center + Vec<3>(0.0, 0.0, -s.radius));
      for (int r = 1; r < rings; ++r) {
        const double polar = pi * r / rings;
        for (int k = 0; k < around; ++k) {
          const double azimuth = 2.0 * pi * k / around;
          v.push_back(s.center + s.radius * Vec<3>(std::sin(polar) * std::cos(azimuth),
                                                   std::sin(polar) * std::sin(azimuth), -std::cos(polar)));
        }
      }
      v.push_back(s.center + Vec<3>(0.0, 0.0, s.radius));
      const int top = static_cast<int>(v.size()) - 1;
      auto ring = [&](int r, int k) { return 1 + (r - 1) * around + (k % around); };
      for (int k = 0; k < around; ++k) {
        t.push_back({0, ring(1, k), ring(1, k + 1)});
        t.push_back({top, ring(rings - 1, k), ring(rings - 1, k + 1)});
        for (int r = 1; r + 1 < rings; ++r) {
          t.push_back({ring(r, k), ring(r + 1, k), ring(r + 1, k + 1)});
          t.push_back({ring(r, k), ring(r + 1, k + 1), ring(r, k + 1)});
        }
      }
      break;
    }
    case Shape3::Type::cylinder: {
      const int around = points_around(s.radius, dp, 24);
      for (const double z : {-half_length(s), half_length(s)})
        for (int k = 0; k < around; ++k) {
          const double azimuth = 2.0 * pi * k / around;
          v.push_back(s.center + Vec<3>(s.radius * std::cos(azimuth), s.radius * std::sin(azimuth), z));
        }
      v.push_back(s.center - Vec<3>(0.0, 0.0, half_length(s)));
      v.push_back(s.center + Vec<3>(0.0, 0.0, half_length(s)));
      const int bottom = 2 * around, top = bottom + 1;
      for (int k = 0; k < around; ++k) {
        const int next = (k + 1) % around;
        t.push_back({k, next, around + next});
        t.push_back({k, around + next, around + k});
        t.push_back({bottom, k, next});
        t.push_back({top, around + k, around + next});
      }
      break;
    }
    case Shape3::Type::mesh:
      break;
  }
  orient_outward(mesh, centroid(s));
  return mesh;
}

std::vector<Vec<3>> body_points(const Shape3& s, int layers, double dp) {
  std::vector<Vec<3>> points;
  switch (s.type) {
    case Shape3::Type::box: {
      const Vec<3> size = s.max - s.min;
      std::array<int, 3> n{}, index{}, last{};
      for (int d = 0; d < 3; ++d) {
        n[d] = std::max(1, static_cast<int>(std::round(size[d] / dp)));
        last[d] = n[d] - 1;
      }
      const std::array<int, 3> first{};
      do {
        int depth = n[0];  // row, counted from the surface
        for (int d = 0; d < 3; ++d) depth = std::min({depth, index[d], n[d] - 1 - index[d]});
        if (depth < layers) {
          Vec<3> x = s.min;
          for (int d = 0; d < 3; ++d) x[d] += (index[d] + 0.5) * size[d] / n[d];
          points.push_back(x);
        }
      } while (next_index(index, first, last));
      break;
    }
    case Shape3::Type::sphere: {
      const double golden_angle = pi * (3.0 - std::sqrt(5.0));
      for (int k = 0; k < layers; ++k) {
        const double r = s.radius - (k + 0.5) * dp;
        if (r < 0.5 * dp) {  // too small for a shell: the centre, unless the last shell is close to it
          if (r > -0.25 * dp) points.push_back(s.center);
          break;
        }
        const int n = std::max(4, static_cast<int>(std::round(4.0 * pi * r * r / (dp * dp))));
        for (int i = 0; i < n; ++i) {
          const double z = 1.0 - 2.0 * (i + 0.5) / n, across = std::sqrt(1.0 - z * z);
          const double azimuth = golden_angle * i + k;  // turn alternate shells against each other
          points.push_back(s.center + r * Vec<3>(across * std::cos(azimuth), across * std::sin(azimuth), z));
        }
      }
      break;
    }
    case Shape3::Type::cylinder: {
      const int slices = std::max(1, static_cast<int>(std::round(s.length / dp)));
      for (int j = 0; j < slices; ++j) {
        const double z = -half_length(s) + (j + 0.5) * s.length / slices;
        const bool end_slice = std::min(j, slices - 1 - j) < layers;  // filled: part of an end cap
        for (int k = 0; end_slice || k < layers; ++k) {
          const double r = s.radius - (k + 0.5) * dp;
          if (r < 0.5 * dp) {  // as for spheres
            if (r > -0.25 * dp) points.push_back(s.center + Vec<3>(0.0, 0.0, z));
            break;
          }
          const int n = points_around(r, dp, 3);
          const double offset = ((k + j) % 2) * pi / n;  // stagger neighbouring rings
          for (int i = 0; i < n; ++i) {
            const double azimuth = offset + 2.0 * pi * i / n;
            points.push_back(s.center + Vec<3>(r * std::cos(azimuth), r * std::sin(azimuth), z));
          }
        }
      }
      break;
    }
    case Shape3::Type::mesh:
      points = s.surface->lattice_points_within(s.lattice_origin, dp, layers * dp);
      break;
  }
  return points;
}

}  // namespace impulse::bodies
