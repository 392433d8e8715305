#include "impulse/geometry/closed_surface.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

#include "impulse/grid_index.hpp"

namespace impulse::geometry {

namespace {

// The tetrahedron (origin, a, b, c) of each triangle, signed by the triangle's orientation.
template <class Visit>
void for_each_tetrahedron(const SurfaceMesh& mesh, Visit&& visit) {
  for (const auto& t : mesh.triangles) {
    const Vec<3>& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec<3>& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec<3>& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    visit(a, b, c, a.dot(b.cross(c)) / 6.0);
  }
}

std::string point_text(const Vec<3>& x) {
  char text[96];
  std::snprintf(text, sizeof text, "(%f, %f, %f)", x.x(), x.y(), x.z());
  return text;
}

}  // namespace

double enclosed_volume(const SurfaceMesh& mesh) {
  double volume = 0.0;
  for_each_tetrahedron(mesh, [&](const Vec<3>&, const Vec<3>&, const Vec<3>&, double v) { volume += v; });
  return volume;
}

Vec<3> enclosed_centroid(const SurfaceMesh& mesh) {
  Vec<3> moment = Vec<3>::Zero();
  for_each_tetrahedron(
      mesh, [&](const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, double v) { moment += v * (a + b + c) / 4.0; });
  return moment / enclosed_volume(mesh);
}

Mat<3> enclosed_inertia_per_mass(const SurfaceMesh& mesh) {
  // The second moments of a tetrahedron with vertices p_k: the integral of x x^T over it is
  // V/20 (sum_k p_k p_k^T + s s^T), s = sum_k p_k (one vertex here is the origin).
  Mat<3> second = Mat<3>::Zero();
  for_each_tetrahedron(mesh, [&](const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, double v) {
    const Vec<3> s = a + b + c;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  });
  const double volume = enclosed_volume(mesh);
  const Vec<3> centre = enclosed_centroid(mesh);
  const Mat<3> about_centre = second / volume - centre * centre.transpose();
  return about_centre.trace() * Mat<3>::Identity() - about_centre;
}

SurfaceMesh offset_mesh(const SurfaceMesh& mesh, double distance) {
  // The distinct unit normals of the faces around each vertex.
  std::vector<std::vector<Vec<3>>> normals(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    const Vec<3>& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec<3> n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                         .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                         .normalized();
    for (const int v : t) {
      auto& around = normals[static_cast<std::size_t>(v)];
      bool seen = false;
      for (const auto& m : around) seen = seen || m.dot(n) > 1.0 - 1e-12;
      if (!seen) around.push_back(n);
    }
  }
  SurfaceMesh out = mesh;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    // The smallest move s with n_f . s = distance for every face f (least squares, least norm).
    const auto& around = normals[v];
    Eigen::MatrixXd planes(static_cast<Eigen::Index>(around.size()), 3);
    for (std::size_t f = 0; f < around.size(); ++f) planes.row(static_cast<Eigen::Index>(f)) = around[f].transpose();
    const Eigen::VectorXd target = Eigen::VectorXd::Constant(planes.rows(), distance);
    out.vertices[v] += Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(planes).solve(target);
  }
  return out;
}

std::string mesh_defects(const SurfaceMesh& mesh) {
  if (mesh.triangles.empty()) return "it has no triangles";
  const auto n = static_cast<int>(mesh.vertices.size());
  // Directed edges: in a closed surface whose triangles all run the same way seen from outside,
  // each appears once and its reverse once.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) return "a triangle refers to a vertex it does not have";
      if (t[k] == t[(k + 1) % 3]) return "a triangle has two equal corners";
    }
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  std::size_t open = 0, flipped = 0;
  const Vec<3>* first_open = nullptr;
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    const int back = reverse == edges.end() ? 0 : reverse->second;
    if (count > 1 || back > 1)
      ++flipped;
    else if (back == 0) {
      ++open;
      if (!first_open) first_open = &mesh.vertices[static_cast<std::size_t>(edge.first)];
    }
  }
  if (open)
    return "it is not closed: " + std::to_string(open) + " edges belong to one triangle only (one at " +
           point_text(*first_open) + ")";
  if (flipped)
    return "its triangles do not all run the same way seen from outside, or more than two meet at an edge (" +
           std::to_string(flipped) + " edges)";
  const double volume = enclosed_volume(mesh);
  if (!(volume > 0.0))
    return "its normals point inward (the triangles run clockwise seen from outside: the enclosed volume is " +
           std::to_string(volume) + " m^3)";
  return "";
}

struct ClosedSurface::Distance {
  vtkSmartPointer<vtkImplicitPolyDataDistance> function = vtkSmartPointer<vtkImplicitPolyDataDistance>::New();
};

ClosedSurface::ClosedSurface(SurfaceMesh mesh) : mesh_(std::move(mesh)), distance_(std::make_unique<Distance>()) {
  if (const std::string defects = mesh_defects(mesh_); !defects.empty()) throw std::invalid_argument(defects);
  lower_ = upper_ = mesh_.vertices.front();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const auto& v : mesh_.vertices) {
    points->InsertNextPoint(v.x(), v.y(), v.z());
    lower_ = lower_.cwiseMin(v);
    upper_ = upper_.cwiseMax(v);
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : mesh_.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(cells);
  distance_->function->SetInput(data);
}

ClosedSurface::~ClosedSurface() = default;

double ClosedSurface::signed_distance(const Vec<3>& x) const {
  double point[3] = {x.x(), x.y(), x.z()};
  return distance_->function->EvaluateFunction(point);
}

std::vector<Vec<3>> ClosedSurface::lattice_points_within(const Vec<3>& origin, double dp, double depth) const {
  std::array<long long, 3> first{}, last{};
  for (int d = 0; d < 3; ++d) {
    first[d] = static_cast<long long>(std::floor((lower_[d] - origin[d]) / dp - 0.5));
    last[d] = static_cast<long long>(std::ceil((upper_[d] - origin[d]) / dp - 0.5));
  }
  std::vector<Vec<3>> points;
  auto index = first;
  do {
    Vec<3> x;
    for (int d = 0; d < 3; ++d) x[d] = origin[d] + (static_cast<double>(index[d]) + 0.5) * dp;
    const double distance = signed_distance(x);
    if (distance < 0.0 && distance >= -depth) points.push_back(x);
  } while (next_index(index, first, last));
  return points;
}

SharedSurface read_stl(const std::string& path, double scale, const Vec<3>& translate) {
  if (!std::ifstream(path)) throw std::runtime_error("cannot open the STL file \"" + path + "\"");
  auto reader = vtkSmartPointer<vtkSTLReader>::New();
  reader->SetFileName(path.c_str());
  reader->MergingOn();  // corners shared by triangles become one vertex, so edges can be matched
  // VTK reports a bad file through its error event; keep the message for ours instead of printing it.
  std::string vtk_message;
  auto on_error = vtkSmartPointer<vtkCallbackCommand>::New();
  on_error->SetClientData(&vtk_message);
  on_error->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto& message = *static_cast<std::string*>(client);
    if (call && message.empty()) message = static_cast<const char*>(call);
  });
  reader->AddObserver(vtkCommand::ErrorEvent, on_error);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, on_error);  // "returned failure": the reader said why
  reader->Update();
  // VTK's message is "ERROR: In <source>, line <n>\n<class> (<address>): <what>\n": keep <what>.
  if (const auto start = vtk_message.rfind("): "); start != std::string::npos) vtk_message.erase(0, start + 3);
  while (!vtk_message.empty() && std::isspace(static_cast<unsigned char>(vtk_message.back()))) vtk_message.pop_back();
  if (!vtk_message.empty() || reader->GetErrorCode() != 0)
    throw std::runtime_error("cannot read the STL file \"" + path + "\"" +
                             (vtk_message.empty() ? "" : ": " + vtk_message));
  vtkPolyData* data = reader->GetOutput();
  SurfaceMesh mesh;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double p[3];
    data->GetPoint(i, p);
    mesh.vertices.push_back(scale * Vec<3>(p[0], p[1], p[2]) + translate);
  }
  auto ids = vtkSmartPointer<vtkIdList>::New();
  vtkCellArray* polys = data->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids)) {
    if (ids->GetNumberOfIds() != 3) continue;
    mesh.triangles.push_back(
        {static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)), static_cast<int>(ids->GetId(2))});
  }
  if (const std::string defects = mesh_defects(mesh); !defects.empty())
    throw std::runtime_error("the STL file \"" + path + "\" is not the surface of a solid: " + defects);
  return std::make_shared<const ClosedSurface>(std::move(mesh));
}

}  // namespace impulse::geometry
