#pragma once
// The error of a segment's Euler angles against their truth as one number per sample: the
// angle of the rotation between the computed and the true segment frame. Near the X–Y–x
// sequence's gimbal lock (Ψ near 0° or 180°) Θ and Φ are each ill-conditioned (only Θ − Φ
// or Θ + Φ is defined), and (Θ, Ψ, Φ) and (Θ + 180°, −Ψ, Φ + 180°) are the same
// orientation, so per-angle differences can read 180° for a frame that is right; the
// rotation between the frames cannot (HurdlingPipeline.ThighEulerAnglesFollowTheTruth
// compares the same way).
#include <cstddef>
#include <vector>

#include <kinelab/io/csv_table.hpp>

#include "series_lookup.hpp"

namespace kinelab_report {

/// The three angles of one segment (the paper's X–Y–x: Θ about X, Ψ about Y, Φ about x).
struct EulerTriple {
  SeriesRef theta, psi, phi;
};

/// For every row of `truth` (columns time_s and the three angles, in degrees) whose time
/// falls on a sample of `computed` with all six angles present: the rotation angle between
/// the two frames, in degrees (0..180). `columns` are the truth's theta, psi, phi columns.
std::vector<double> orientation_errors_deg(const EulerTriple& computed, const kinelab::io::CsvTable& truth,
                                           std::size_t time_column, const std::size_t (&columns)[3]);

}  // namespace kinelab_report
