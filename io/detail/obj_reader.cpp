// OBJ reading on top of tinyobjloader (io/detail/obj_reader.hpp).
#include "io/detail/obj_reader.hpp"

#include "io/detail/input_path.hpp"
#include "io/detail/obj_numbers.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"

#include <tiny_obj_loader.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <new>
#include <sstream>

namespace icetank::detail {

namespace {

// Garbage bytes (a binary file, a PNG renamed to .obj) would parse as an OBJ with no faces; say what it is.
bool looksBinary(const std::string& text) {
  const std::size_t n = std::min<std::size_t>(text.size(), 4096);
  std::size_t odd = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0) return true;
    if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++odd;
  }
  return n > 0 && odd * 20 > n;
}

// A face is convex when, walking its corners, every turn has the sign of its (Newell) normal.
bool convexFace(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) n += p[k].cross(p[(k + 1) % p.size()]);
  double scale = 0;
  for (std::size_t k = 0; k < p.size(); ++k) scale = std::max(scale, (p[(k + 1) % p.size()] - p[k]).squaredNorm());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d e0 = p[(k + 1) % p.size()] - p[k];
    const Eigen::Vector3d e1 = p[(k + 2) % p.size()] - p[(k + 1) % p.size()];
    if (e0.cross(e1).dot(n) < -1e-12 * scale * n.norm()) return false;
  }
  return true;
}

// A non-convex polygonal face is triangulated by tinyobjloader's own ear clipping: the face is handed to it
// alone, as a one-face OBJ text (17 significant digits round-trip the coordinates exactly).
std::vector<std::array<std::uint32_t, 3>> earClip(const std::vector<Eigen::Vector3d>& p) {
  std::string text;
  char buf[96];
  for (const auto& v : p) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    text += buf;
  }
  text += "f";
  for (std::size_t k = 0; k < p.size(); ++k) text += " " + std::to_string(k + 1);
  text += "\n";
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  std::vector<std::array<std::uint32_t, 3>> out;
  if (!reader.ParseFromString(text, "", config) || reader.GetShapes().empty()) return out;
  const auto& idx = reader.GetShapes()[0].mesh.indices;
  for (std::size_t k = 0; k + 2 < idx.size(); k += 3)
    out.push_back({static_cast<std::uint32_t>(idx[k].vertex_index), static_cast<std::uint32_t>(idx[k + 1].vertex_index),
                   static_cast<std::uint32_t>(idx[k + 2].vertex_index)});
  return out;
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

ObjTriangles readObjTriangles(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw InputError(path, "scale", "scale lambda = " + std::to_string(scale) + "; expected a finite value > 0");
  rejectDirectory(path, "a Wavefront OBJ file");
  const std::string text = readInputFile(path, "mesh file", kMaxMeshFileBytes);
  if (text.empty()) throw InputError(path, "", "the mesh file is empty; expected a Wavefront OBJ file");
  if (looksBinary(text))
    throw InputError(path, "", "the file holds binary data; expected a Wavefront OBJ text file (v/f lines)");
  checkObjNumbers(text, path);

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;   // we triangulate, to keep each triangle's OBJ face number
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  try {
    if (!reader.ParseFromString(text, "", config))
      throw InputError(path, "", "not a valid OBJ file: " + firstLine(reader.Error()));
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "the mesh does not fit in memory; expected a smaller mesh");
  }

  ObjTriangles out;
  const auto& v = reader.GetAttrib().vertices;
  out.obj_vertex_count = v.size() / 3;
  for (const std::string& w : {std::string("Degenerated face"), std::string("invalid vertex index")})
    if (reader.Warning().find(w) != std::string::npos)
      throw InputError(path, "", "a face has fewer than 3 corners or a vertex index out of range (" +
                                     firstLine(reader.Warning()) + "); expected faces of 3 or more valid vertices");

  // Weld bit-identical positions; a sorted map keeps the numbering deterministic.
  std::vector<std::uint32_t> welded(out.obj_vertex_count);
  std::map<std::array<double, 3>, std::uint32_t> seen;
  for (std::size_t i = 0; i < out.obj_vertex_count; ++i) {
    const std::array<double, 3> p = {v[3 * i] * scale, v[3 * i + 1] * scale, v[3 * i + 2] * scale};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path, "vertex " + std::to_string(i + 1),
                       "coordinate is not a finite number; expected x y z in metres (before scaling)");
    const auto [it, inserted] = seen.emplace(p, static_cast<std::uint32_t>(out.mesh.vertices_m.size()));
    if (inserted) {
      out.mesh.vertices_m.emplace_back(p[0], p[1], p[2]);
      out.obj_vertex.push_back(static_cast<std::uint32_t>(i + 1));
    }
    welded[i] = it->second;
  }

  std::uint32_t face_number = 0;
  for (const auto& shape : reader.GetShapes()) {
    if (shape.mesh.num_face_vertices.empty()) continue;
    const auto piece = static_cast<std::uint32_t>(out.piece_names.size());
    out.piece_names.push_back(shape.name.empty() ? "piece " + std::to_string(piece + 1) : shape.name);
    std::size_t offset = 0;
    for (const unsigned char corner_count : shape.mesh.num_face_vertices) {
      const std::size_t corners = corner_count;
      ++face_number;
      std::vector<std::uint32_t> ids;
      for (std::size_t k = 0; k < corners; ++k) {
        const int vi = shape.mesh.indices[offset + k].vertex_index;
        if (vi < 0 || static_cast<std::size_t>(vi) >= out.obj_vertex_count)
          throw InputError(path, "face " + std::to_string(face_number),
                           "vertex index out of range; expected 1.." + std::to_string(out.obj_vertex_count));
        ids.push_back(welded[static_cast<std::size_t>(vi)]);
      }
      offset += corners;
      std::vector<std::array<std::uint32_t, 3>> tris;
      if (corners == 3) {
        tris.push_back({ids[0], ids[1], ids[2]});
      } else {
        std::vector<Eigen::Vector3d> pts;
        for (auto id : ids) pts.push_back(out.mesh.vertices_m[id]);
        if (convexFace(pts)) {
          for (std::size_t k = 1; k + 1 < corners; ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});   // fan
        } else {
          for (const auto& t : earClip(pts)) tris.push_back({ids[t[0]], ids[t[1]], ids[t[2]]});
          if (tris.size() != corners - 2)
            throw InputError(path, "face " + std::to_string(face_number),
                             "this non-convex face of " + std::to_string(corners) +
                                 " corners could not be triangulated; expected a planar, simple polygon");
        }
      }
      for (const auto& t : tris) {
        out.mesh.triangles.push_back(t);
        out.obj_face.push_back(face_number);
        out.piece.push_back(piece);
      }
    }
  }
  out.obj_face_count = face_number;
  if (out.mesh.triangles.empty())
    throw InputError(path, "", "the file has no faces (" + std::to_string(out.obj_vertex_count) +
                                   " vertices); expected a Wavefront OBJ mesh with `f` lines");
  if (!reader.Warning().empty()) out.warnings.push_back(firstLine(reader.Warning()));
  return out;
}

}  // namespace icetank::detail
