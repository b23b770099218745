// ParaView output: a snapshot of the particles and their contacts as VTK
// XML PolyData files (.vtp, binary appended data) and a time collection per
// kind (.pvd), written by the vtk_writer plugin during a run and by
// `gouge export-vtk` from a finished run's HDF5 snapshots; both go through
// write_vtk_snapshot(), so they give the same bytes.
//
// In DIR, for snapshot k at time t:
//   particles_<k>.vtp  one point per particle (uid order), its position
//                      wrapped into the periodic cell, with point data
//                      radius, velocity (3 components), omega, group, uid,
//                      displacement since the reference snapshot
//                      (unwrapped, 3 components) and ghost (0); then, for
//                      each disk that crosses a periodic boundary, a copy
//                      at its image across it (ghost 1), so a Glyph of
//                      disks (scale by radius) shows every disk whole;
//   contacts_<k>.vtp   one line per real contact, from particle 1's centre
//                      to particle 2's image that touches it, with cell
//                      data fn, fs (the shear force's magnitude) and sliding;
//   particles.pvd, contacts.pvd   the collections (timestep = t).
// The groups' names are written as field data (group_names, one string per
// group index).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gouge::vtk {

// One snapshot, particles in uid order (index = uid), contacts by uid.
struct Snapshot {
  double time = 0.0;
  double period[2] = {0.0, 0.0};  // 0: not periodic
  std::vector<double> x, y, radius, vx, vy, omega;
  std::vector<std::int32_t> group, uid;
  std::vector<double> ref_x, ref_y;  // the displacement's reference, same order
  std::vector<std::string> group_names;
  // Real contacts only; id2 < 0 (a flat wall) is left out.
  std::vector<std::int32_t> id1, id2, shift_x, shift_y, sliding;
  std::vector<double> fn, fs;
};

// Writes particles_<index>.vtp and contacts_<index>.vtp in dir (each under a
// temporary name, then renamed). Throws Error naming the file.
void write_snapshot(const std::string& dir, std::int64_t index, const Snapshot& s);

// The .pvd collections of dir's snapshots: entries (index, time) in order.
struct Entry {
  std::int64_t index;
  double time;
};
void write_collections(const std::string& dir, const std::vector<Entry>& entries);
// The entries of dir/particles.pvd as written by write_collections ({} if absent).
std::vector<Entry> read_collection(const std::string& dir);

// "particles_000012.vtp"
std::string file_name(const std::string& kind, std::int64_t index);

}  // namespace gouge::vtk
