// Vessel meshes from OBJ files (io/obj_mesh.hpp).
#include "io/obj_mesh.hpp"

#include "io/detail/convex_piece.hpp"
#include "io/detail/obj_reader.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/mass_properties.hpp"

#include <iomanip>
#include <sstream>

namespace icetank {

namespace {

// The piece's own vertices (in ascending mesh order, renumbered from 0) and triangles.
struct PieceGeometry {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> vertex_number, face_number;
};

PieceGeometry pieceGeometry(const detail::ObjTriangles& obj, std::uint32_t piece) {
  PieceGeometry g;
  std::vector<std::int64_t> local(obj.mesh.vertices_m.size(), -1);
  for (std::size_t t = 0; t < obj.mesh.triangles.size(); ++t)
    if (obj.piece[t] == piece)
      for (auto v : obj.mesh.triangles[t]) local[v] = 0;
  for (std::size_t v = 0; v < local.size(); ++v)
    if (local[v] == 0) {
      local[v] = static_cast<std::int64_t>(g.points.size());
      g.points.push_back(obj.mesh.vertices_m[v]);
      g.vertex_number.push_back(obj.obj_vertex[v]);
    }
  for (std::size_t t = 0; t < obj.mesh.triangles.size(); ++t)
    if (obj.piece[t] == piece) {
      const auto& tri = obj.mesh.triangles[t];
      g.triangles.push_back({static_cast<std::uint32_t>(local[tri[0]]), static_cast<std::uint32_t>(local[tri[1]]),
                             static_cast<std::uint32_t>(local[tri[2]])});
      g.face_number.push_back(obj.obj_face[t]);
    }
  return g;
}

}  // namespace

TriangleMesh loadFluidMesh(const std::string& path, double scale) {
  detail::ObjTriangles obj = detail::readObjTriangles(path, scale);
  requireClosedMesh(obj.mesh, path, MeshNumbering{&obj.obj_vertex, &obj.obj_face});
  // The checks above guarantee two faces per edge, so this cannot fail; keep the bug visible if it does.
  if (!obj.mesh.buildConnectivity())
    throw InputError(path, "", "internal: connectivity failed on a mesh that passed the checks");
  return std::move(obj.mesh);
}

std::vector<ConvexPolyhedron> loadCollisionPieces(const std::string& path, double scale) {
  const detail::ObjTriangles obj = detail::readObjTriangles(path, scale);
  std::vector<ConvexPolyhedron> pieces;
  for (std::uint32_t p = 0; p < obj.piece_names.size(); ++p) {
    const PieceGeometry g = pieceGeometry(obj, p);
    ConvexPolyhedron piece;
    const auto problem =
        detail::buildConvexPiece(g.points, g.triangles, g.vertex_number, g.face_number, obj.piece_names[p], piece);
    if (!problem.message.empty()) throw InputError(path, problem.element, problem.message);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

MeshReport inspectMesh(const std::string& path, double scale) {
  MeshReport r;
  r.path = path;
  r.scale = scale;
  detail::ObjTriangles obj;
  try {
    obj = detail::readObjTriangles(path, scale);
  } catch (const InputError& e) {
    r.read_error = e.what();
    return r;
  }
  r.readable = true;
  r.obj_vertices = obj.obj_vertex_count;
  r.obj_faces = obj.obj_face_count;
  r.vertices = obj.mesh.vertices_m.size();
  r.triangles = obj.mesh.triangles.size();
  r.bbox_min_m = r.bbox_max_m = obj.mesh.vertices_m[obj.mesh.triangles[0][0]];
  for (const auto& t : obj.mesh.triangles)
    for (auto v : t) r.bbox_min_m = r.bbox_min_m.cwiseMin(obj.mesh.vertices_m[v]),
                     r.bbox_max_m = r.bbox_max_m.cwiseMax(obj.mesh.vertices_m[v]);
  r.defects = findClosedMeshDefects(obj.mesh, MeshNumbering{&obj.obj_vertex, &obj.obj_face}, 20);
  r.closed = true;
  r.consistently_oriented = true;
  for (const auto& d : r.defects) {
    if (d.kind == MeshDefect::Kind::OpenEdge || d.kind == MeshDefect::Kind::NonManifoldEdge) r.closed = false;
    if (d.kind == MeshDefect::Kind::InconsistentOrientation) r.consistently_oriented = false;
  }
  if (r.defects.size() >= 20) r.closed = r.consistently_oriented = false;   // unknown: defects were cut off
  const MeshMassProperties m = computeMassProperties(obj.mesh, 1.0);
  r.volume_m3 = m.volume_m3;
  r.center_of_volume_m = m.center_of_mass_m;
  r.principal_inertia_per_density_m5 = m.principal_inertia_kgm2;
  r.principal_axes = m.principal_to_mesh;
  for (std::uint32_t p = 0; p < obj.piece_names.size(); ++p) {
    const PieceGeometry g = pieceGeometry(obj, p);
    ConvexPolyhedron piece;
    const auto problem =
        detail::buildConvexPiece(g.points, g.triangles, g.vertex_number, g.face_number, obj.piece_names[p], piece);
    MeshReport::Piece info;
    info.name = obj.piece_names[p];
    info.triangles = g.triangles.size();
    info.convex = problem.message.empty();
    info.problem = problem.message;
    info.hull_faces = info.convex ? piece.face_normals.size() : 0;
    r.pieces.push_back(std::move(info));
  }
  return r;
}

std::string formatMeshReport(const MeshReport& r) {
  std::ostringstream s;
  s << std::setprecision(6);
  s << "mesh " << r.path << " (scale " << r.scale << ")\n";
  if (!r.readable) {
    s << "  unreadable: " << r.read_error << "\n";
    return s.str();
  }
  const auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream o;
    o << std::setprecision(6) << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return o.str();
  };
  s << "  OBJ: " << r.obj_vertices << " vertices, " << r.obj_faces << " faces; after welding and triangulation: "
    << r.vertices << " vertices, " << r.triangles << " triangles\n";
  s << "  bounding box [m]: " << vec(r.bbox_min_m) << " to " << vec(r.bbox_max_m) << "\n";
  s << "  closed: " << (r.closed ? "yes" : "no") << ", consistently oriented: "
    << (r.consistently_oriented ? "yes" : "no") << "\n";
  s << "  volume [m^3]: " << r.volume_m3 << "\n";
  s << "  centre of volume [m]: " << vec(r.center_of_volume_m) << "\n";
  s << "  principal inertia per unit density [m^5]: " << vec(r.principal_inertia_per_density_m5) << "\n";
  s << "  principal axes (columns, mesh frame): " << vec(r.principal_axes.col(0)) << " "
    << vec(r.principal_axes.col(1)) << " " << vec(r.principal_axes.col(2)) << "\n";
  if (r.defects.empty()) {
    s << "  fluid mesh: ok\n";
  } else {
    s << "  fluid mesh: " << r.defects.size() << (r.defects.size() >= 20 ? "+" : "") << " defect(s)\n";
    for (const auto& d : r.defects) s << "    " << d.element << ": " << d.message << "\n";
  }
  s << "  collision pieces (one per OBJ object/group): " << r.pieces.size() << "\n";
  for (const auto& p : r.pieces) {
    s << "    '" << p.name << "': " << p.triangles << " triangles, ";
    if (p.convex) s << "convex, " << p.hull_faces << " polygonal faces\n";
    else s << "not usable: " << p.problem << "\n";
  }
  return s.str();
}

}  // namespace icetank
