// XDMF 3 description of the snapshots (see xdmf_writer.hpp).
#include "io/xdmf_writer.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace icetank {

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// One <DataItem> referencing an HDF5 dataset.
void dataItem(std::ostringstream& o, const std::string& indent, const std::string& dims, const char* number_type,
              int precision, const std::string& h5, const std::string& dataset) {
  o << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type << "\" Precision=\""
    << precision << "\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>\n";
}

}  // namespace

std::string xdmfText(const std::string& h5_file_name, const std::vector<XdmfSnapshotEntry>& entries,
                     const XdmfTankEntry& tank) {
  const std::string h5 = xmlEscape(h5_file_name);
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"floes\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshotEntry& e : entries) {
    // ParaView's readers fail on zero-sized data items: a snapshot without floes is left out of the
    // collection (it stays in the HDF5 file).
    if (e.floes == 0) continue;
    const std::string g = xmlEscape(e.group);
    const std::string n = std::to_string(e.floes);
    const std::string in = "          ";
    o << "      <Grid Name=\"" << g.substr(g.find_last_of('/') + 1) << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << e.time_s << "\"/>\n"
      // Mixed topology: per cell the type id 3 (polygon), its vertex count, then its vertex indices.
      << "        <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << n << "\">\n";
    dataItem(o, in, std::to_string(e.topology_length), "Int", 8, h5, g + "/xdmf_topology");
    o << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XY\">\n";
    dataItem(o, in, std::to_string(e.vertices) + " 2", "Float", 8, h5, g + "/vertices_m");
    o << "        </Geometry>\n";
    const struct { const char* name; const char* dataset; const char* type; int precision; } fields[] = {
        {"id", "/id", "Int", 8},   // stored as uint64; ids stay below 2^63, so the bits read as Int 8 agree
        {"generation", "/generation", "Int", 4},
        {"speed_mps", "/speed_mps", "Float", 8},
        {"thickness_m", "/thickness_m", "Float", 8},
    };
    for (const auto& f : fields) {
      o << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
      dataItem(o, in, n, f.type, f.precision, h5, g + f.dataset);
      o << "        </Attribute>\n";
    }
    o << "      </Grid>\n";
  }
  o << "    </Grid>\n";
  // The vessel: its fluid mesh at each snapshot's pose (vertices moved to the world frame by the writer).
  bool any_vessel = false;
  for (const XdmfSnapshotEntry& e : entries) any_vessel = any_vessel || (e.vessel_vertices > 0 && e.vessel_triangles > 0);
  if (any_vessel) {
    o << "    <Grid Name=\"vessel\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    const std::string in = "          ";
    for (const XdmfSnapshotEntry& e : entries) {
      if (e.vessel_vertices == 0 || e.vessel_triangles == 0) continue;
      const std::string g = xmlEscape(e.group);
      o << "      <Grid Name=\"vessel_" << g.substr(g.find_last_of('/') + 1) << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << e.time_s << "\"/>\n"
        << "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << e.vessel_triangles << "\">\n";
      dataItem(o, in, std::to_string(e.vessel_triangles) + " 3", "UInt", 4, h5, "/vessel/fluid_triangles");
      o << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n";
      dataItem(o, in, std::to_string(e.vessel_vertices) + " 3", "Float", 8, h5, g + "/vessel_fluid_vertices_m");
      o << "        </Geometry>\n"
        << "      </Grid>\n";
    }
    o << "    </Grid>\n";
  }
  // The tank: static, so ParaView shows it at every time.
  if (tank.quads > 0) {
    const std::string in = "        ";
    o << "    <Grid Name=\"tank\" GridType=\"Uniform\">\n"
      << "      <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << tank.quads << "\">\n";
    dataItem(o, in, std::to_string(tank.quads) + " 4", "Int", 8, h5, "/tank/xdmf_quads");
    o << "      </Topology>\n"
      << "      <Geometry GeometryType=\"XYZ\">\n";
    dataItem(o, in, std::to_string(tank.vertices) + " 3", "Float", 8, h5, "/tank/xdmf_vertices_m");
    o << "      </Geometry>\n"
      << "      <Attribute Name=\"part\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    dataItem(o, in, std::to_string(tank.quads), "Int", 8, h5, "/tank/xdmf_part");
    o << "      </Attribute>\n"
      << "    </Grid>\n";
  }
  o << "  </Domain>\n"
    << "</Xdmf>\n";
  return o.str();
}

XdmfWriter::XdmfWriter(std::string path, std::string h5_file_name)
    : path_(std::move(path)), h5_file_name_(std::move(h5_file_name)) {}

void XdmfWriter::add(const XdmfSnapshotEntry& entry) {
  entries_.push_back(entry);
  write();
}

void XdmfWriter::write() const {
  // Through a temporary file and rename(2): a reader (or a crash) never sees half a file.
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("XDMF: cannot open '" + tmp + "' for writing");
    f << xdmfText(h5_file_name_, entries_, tank_);
    if (!f) throw std::runtime_error("XDMF: writing '" + tmp + "' failed");
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("XDMF: cannot rename '" + tmp + "' to '" + path_ + "'");
}

}  // namespace icetank
