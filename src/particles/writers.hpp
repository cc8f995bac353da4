// Frames written for other codes: CSV, VTK XML PolyData (.vtp), H5Part, and VTK ImageData (.vti)
// for cells. Each file is built whole in memory and renamed into place (core/fs.hpp), so a failed
// write leaves nothing, and an existing file is replaced only by the finished one.
//
// The frame is given by the toolkit's names, one component each: x and y (required), z, u, v,
// w, and any others (p, rho, mass, volume, h, ...); an array of k > 1 components NAME is written
// as NAME_0 .. NAME_k-1 where a format has only scalars (CSV, H5Part).
//   csv     one header line of names, then one row per particle, each number the shortest text
//           that reads back to the same double; x, y, u, v, p, rho, mass, volume, h first (those
//           present), the others by name. No time: CSV has no place for it.
//   vtp     Points (x, y, z; z = 0 when absent), one vertex per particle, PointData U (u, v, w)
//           and every array but x, y, z as itself, FieldData TimeValue; raw appended Float64,
//           little-endian, UInt64 headers (as the built-in SPH's particles.vtp).
//   h5part  group Step#0: 1-D float64 datasets x, y, z, u, v, w (z and w zeros when absent) and
//           the rest; attribute TimeValue (float64) on the group. Through HDF5's C API.
//   vti     the frame must be the cells of an N x N image from the origin in row order (x
//           fastest), x = (i + 1/2) d: WholeExtent 0 N 0 N 0 0, Spacing d, CellData as vtp's
//           PointData, FieldData TimeValue. UsageError for a frame that is not.
#pragma once

#include <string>

#include "particles/format.hpp"
#include "particles/frame.hpp"

namespace wctgv::particles {

// UsageError for a format it does not write (auto, vtu, vtk, pvd, pysph, npz); IoError naming
// the path when it cannot be written. std::invalid_argument for a frame without x and y or with
// an array of a size other than count x components (a caller's bug, not the user's).
void writeFrame(const std::string& path, Format format, const Frame& frame);

// The formats writeFrame writes, as parseFormat names them: "csv, vtp, h5part, vti".
std::string writtenFormats();

}  // namespace wctgv::particles
