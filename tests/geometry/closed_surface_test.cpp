// Closed surfaces from STL files: mass properties against closed forms, the checks that refuse
// what is not the surface of a solid, the signed distance against the exact one of a box, and
// the STL reader.
#include "impulse/geometry/closed_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "impulse/geometry/prism.hpp"
#include "stl_files.hpp"

namespace {

using namespace impulse;
using geometry::ClosedSurface;
using geometry::SurfaceMesh;

// The section of the solid below y = 2 - x (a 45-degree slope), counter-clockwise.
const std::vector<Vec<2>> slope_section{{-1.0, -1.5}, {3.0, -1.5}, {3.0, -1.0}, {-1.0, 3.0}};

const Vec<3> lo(0.1, -0.2, 0.3), hi(0.5, 0.4, 0.5);  // a 0.4 x 0.6 x 0.2 m box

std::string temporary(const std::string& name) {
  const auto dir = std::filesystem::path(IMPULSE_BINARY_DIR) / "test_stl";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(ClosedSurface, BoxMassPropertiesMatchClosedForms) {
  const SurfaceMesh box = test_stl::box_mesh(lo, hi);
  EXPECT_NEAR(geometry::enclosed_volume(box), 0.4 * 0.6 * 0.2, 1e-15);
  EXPECT_TRUE(geometry::enclosed_centroid(box).isApprox(0.5 * (lo + hi), 1e-14));
  const Mat<3> inertia = geometry::enclosed_inertia_per_mass(box);
  const Vec<3> expected = Vec<3>(0.36 + 0.04, 0.16 + 0.04, 0.16 + 0.36) / 12.0;
  EXPECT_TRUE(inertia.diagonal().isApprox(expected, 1e-13)) << inertia;
  EXPECT_NEAR((inertia - Mat<3>(inertia.diagonal().asDiagonal())).norm(), 0.0, 1e-15);
}

// A box turned about z by 30 degrees: the tensor is R diag(I) R^T, products of inertia included.
TEST(ClosedSurface, TurnedBoxInertiaTensorIsTheRotatedDiagonal) {
  SurfaceMesh box = test_stl::box_mesh(lo, hi);
  const Mat<3> R = Eigen::AngleAxisd(pi / 6.0, Vec<3>::UnitZ()).toRotationMatrix();
  for (auto& v : box.vertices) v = R * v;
  const Vec<3> moments = Vec<3>(0.36 + 0.04, 0.16 + 0.04, 0.16 + 0.36) / 12.0;
  const Mat<3> expected = R * moments.asDiagonal() * R.transpose();
  EXPECT_LT((geometry::enclosed_inertia_per_mass(box) - expected).norm(), 1e-14 * expected.norm());
  EXPECT_TRUE(geometry::enclosed_centroid(box).isApprox(R * 0.5 * (lo + hi), 1e-14));
}

// Moving every face out by d: a box becomes the box d larger on every side; a slanted prism
// (three planes at each corner) has every face plane d out from the original one.
TEST(ClosedSurface, OffsetMeshMovesEveryFaceOut) {
  const double d = 0.01;
  const SurfaceMesh box = geometry::offset_mesh(test_stl::box_mesh(lo, hi), d);
  const SurfaceMesh larger = test_stl::box_mesh(lo.array() - d, hi.array() + d);
  ASSERT_EQ(box.vertices.size(), larger.vertices.size());
  for (std::size_t v = 0; v < box.vertices.size(); ++v)
    EXPECT_LT((box.vertices[v] - larger.vertices[v]).norm(), 1e-15) << box.vertices[v].transpose();
  const SurfaceMesh prism = geometry::prism_mesh(slope_section, -1.0, 1.0);
  const SurfaceMesh moved = geometry::offset_mesh(prism, d);
  for (std::size_t f = 0; f < prism.triangles.size(); ++f) {
    const auto& t = prism.triangles[f];
    const Vec<3>& a = prism.vertices[static_cast<std::size_t>(t[0])];
    const Vec<3> n = (prism.vertices[static_cast<std::size_t>(t[1])] - a)
                         .cross(prism.vertices[static_cast<std::size_t>(t[2])] - a)
                         .normalized();
    for (const int v : t) EXPECT_NEAR(n.dot(moved.vertices[static_cast<std::size_t>(v)] - a), d, 1e-14);
  }
}

// A prism over a concave polygon (an L, given clockwise): closed and facing out, its volume the
// polygon's area times its length, its centroid the L's at mid-length; a bow tie is refused.
TEST(ClosedSurface, PrismOverAConcavePolygon) {
  const std::vector<Vec<2>> clockwise{{0, 0.3}, {0.1, 0.3}, {0.1, 0.1}, {0.3, 0.1}, {0.3, 0}, {0, 0}};
  const SurfaceMesh l = geometry::prism_mesh(clockwise, -0.1, 0.3);
  EXPECT_EQ(geometry::mesh_defects(l), "");
  EXPECT_EQ(l.triangles.size(), 2u * 6u + 2u * 4u);
  EXPECT_NEAR(geometry::enclosed_volume(l), 0.05 * 0.4, 1e-15);
  EXPECT_TRUE(geometry::enclosed_centroid(l).isApprox(Vec<3>(0.11, 0.11, 0.1), 1e-13));
  const std::vector<Vec<2>> bow_tie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_THROW(geometry::prism_mesh(bow_tie, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(geometry::prism_mesh(clockwise, 0.3, 0.3), std::invalid_argument);
}

TEST(ClosedSurface, DefectsAreNamed) {
  const SurfaceMesh box = test_stl::box_mesh(lo, hi);
  EXPECT_EQ(geometry::mesh_defects(box), "");
  EXPECT_EQ(geometry::mesh_defects(SurfaceMesh{}), "it has no triangles");
  SurfaceMesh open = box;
  open.triangles.pop_back();
  EXPECT_NE(geometry::mesh_defects(open).find("not closed: 3 edges belong to one triangle only"), std::string::npos)
      << geometry::mesh_defects(open);
  SurfaceMesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_NE(geometry::mesh_defects(flipped).find("do not all run the same way"), std::string::npos)
      << geometry::mesh_defects(flipped);
  SurfaceMesh inverted = box;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(geometry::mesh_defects(inverted).find("normals point inward"), std::string::npos)
      << geometry::mesh_defects(inverted);
  EXPECT_THROW(ClosedSurface{open}, std::invalid_argument);
}

// The signed distance of a box is known in closed form: minus the distance to the nearest face
// inside; the distance to the nearest point of the box outside.
TEST(ClosedSurface, SignedDistanceOfABoxIsExact) {
  const ClosedSurface box(test_stl::box_mesh(lo, hi));
  auto exact = [](const Vec<3>& x) {
    const Vec<3> below = lo - x, above = x - hi;
    const Vec<3> outside = below.cwiseMax(above).cwiseMax(0.0);
    if (outside.norm() > 0.0) return outside.norm();
    return below.cwiseMax(above).maxCoeff();
  };
  int checked = 0;
  for (double x = 0.0; x <= 0.6; x += 0.037)
    for (double y = -0.3; y <= 0.5; y += 0.041)
      for (double z = 0.2; z <= 0.6; z += 0.043) {
        const Vec<3> p(x, y, z);
        EXPECT_NEAR(box.signed_distance(p), exact(p), 1e-12) << p.transpose();
        ++checked;
      }
  EXPECT_GT(checked, 1000);
  EXPECT_TRUE(box.lower().isApprox(lo) && box.upper().isApprox(hi));
}

TEST(ClosedSurface, ReadsAnStlFileScaledAndMoved) {
  const std::string path = temporary("box_mm.stl");
  // The box in millimetres, as CAD programs write it.
  test_stl::write_ascii_stl(path, test_stl::box_mesh(1000.0 * lo, 1000.0 * hi));
  const auto surface = geometry::read_stl(path, 0.001, Vec<3>(1.0, 2.0, 3.0));
  EXPECT_EQ(surface->mesh().vertices.size(), 8u);  // corners merged
  EXPECT_EQ(surface->mesh().triangles.size(), 12u);
  EXPECT_NEAR(geometry::enclosed_volume(surface->mesh()), 0.048, 1e-14);
  EXPECT_TRUE(surface->lower().isApprox(lo + Vec<3>(1.0, 2.0, 3.0), 1e-14));
  EXPECT_NEAR(surface->signed_distance(0.5 * (lo + hi) + Vec<3>(1.0, 2.0, 3.0)), -0.1, 1e-12);
}

TEST(ClosedSurface, BadFilesAreErrorsNamingThem) {
  auto message = [](const std::string& path) {
    try {
      geometry::read_stl(path, 1.0, Vec<3>::Zero());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = temporary("missing.stl");
  std::filesystem::remove(missing);
  EXPECT_EQ(message(missing), "cannot open the STL file \"" + missing + "\"");
  const std::string garbage = temporary("garbage.stl");
  std::ofstream(garbage) << "solid nothing\nthis is no facet\n";
  EXPECT_EQ(message(garbage).find("cannot read the STL file \"" + garbage + "\": STLReader: error while reading file"),
            0u)
      << message(garbage);
  EXPECT_NE(message(garbage).find("at line 2"), std::string::npos) << message(garbage);
  SurfaceMesh open = test_stl::box_mesh(lo, hi);
  open.triangles.pop_back();
  const std::string open_file = temporary("open.stl");
  test_stl::write_ascii_stl(open_file, open);
  EXPECT_EQ(
      message(open_file).find("the STL file \"" + open_file + "\" is not the surface of a solid: it is not closed"), 0u)
      << message(open_file);
}

}  // namespace
