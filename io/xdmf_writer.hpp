#pragma once
// XDMF (eXtensible Data Model and Format, version 3) description of the floe snapshots of a result file,
// written beside the HDF5 file so that ParaView opens the snapshots as polygons: one temporal collection,
// one grid per snapshot, Mixed topology (polygon cells of any vertex count), XY geometry from the snapshot's
// world-frame outline vertices, and the cell fields id, generation and speed. Beside it (issue 17, item 1)
// a temporal collection "vessel" (the fluid mesh's triangles, static in /vessel/fluid_triangles, at each
// snapshot's world-frame vertices) and a static grid "tank" (the four walls and the water plane as quads),
// so that the whole scene opens at once. The XDMF holds no data, only
// references "result.h5:/snapshots/000010/vertices_m"; it is rewritten after every snapshot (atomically,
// through a temporary file and a rename), so it matches the HDF5 file of a run that stops early.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace icetank {

// One snapshot as the XDMF file references it.
struct XdmfSnapshotEntry {
  std::string group;                  // HDF5 group, e.g. "/snapshots/000010"
  double time_s = 0;
  std::uint64_t floes = 0;            // cells
  std::uint64_t vertices = 0;         // rows of vertices_m
  std::uint64_t topology_length = 0;  // entries of xdmf_topology: per floe 3 (polygon), count, indices
  std::uint64_t vessel_vertices = 0;  // rows of vessel_fluid_vertices_m (0: no vessel grid at this time)
  std::uint64_t vessel_triangles = 0; // rows of /vessel/fluid_triangles
};

// The static tank grid: quads of /tank/xdmf_quads over /tank/xdmf_vertices_m, cell field /tank/xdmf_part.
struct XdmfTankEntry {
  std::uint64_t vertices = 0, quads = 0;   // 0 quads: no tank grid
};

// The XML text for `entries`, referencing datasets of `h5_file_name` (relative to the XDMF file).
std::string xdmfText(const std::string& h5_file_name, const std::vector<XdmfSnapshotEntry>& entries,
                     const XdmfTankEntry& tank = {});

class XdmfWriter {
 public:
  // path: the .xmf file; h5_file_name: the HDF5 file name as the XDMF refers to it (same folder).
  XdmfWriter(std::string path, std::string h5_file_name);
  void add(const XdmfSnapshotEntry& entry);   // records a snapshot and rewrites the file
  void setTank(const XdmfTankEntry& tank) { tank_ = tank; }   // the static tank grid (next write on)
  void write() const;                          // writes the whole file (tmp + rename)
  // Replaces the entries without writing (a restarted run: the snapshots its checkpoint knows).
  void setEntries(std::vector<XdmfSnapshotEntry> entries) { entries_ = std::move(entries); }
  const std::vector<XdmfSnapshotEntry>& entries() const { return entries_; }

 private:
  std::string path_, h5_file_name_;
  std::vector<XdmfSnapshotEntry> entries_;
  XdmfTankEntry tank_;
};

}  // namespace icetank
