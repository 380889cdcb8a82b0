// Bounds on what hydronet reads, in one place. Every input a user (or a
// damaged or hostile file) controls that sizes memory or work is checked
// against one of these before the work is done, so that no input can make a
// run allocate without bound, hang or overflow a counter: it is refused with
// an InputError (exit 2) that names the file, the JSON pointer (or the field)
// and the limit. Each bound is far above what a model needs; the comment says
// why the value is enough. Layers above base enforce the bounds named for
// their concepts (docs/netlist-format.md, docs/vehicle-format.md, docs/cli.md).
#pragma once

#include <cstdint>

namespace hydronet {

// ---- Files (base: read_text_file, read_json_file) ----

// Input files larger than this are refused (a netlist of a million components
// is ~150 MB; a road table of a million rows ~40 MB).
inline constexpr unsigned long long kMaxInputFileBytes = 1ull << 31;

// JSON arrays and objects nested deeper than this are refused: no netlist
// needs more than ~6 levels, and nlohmann-json's dump() and copies recurse,
// so unbounded nesting would overflow the stack.
inline constexpr int kMaxJsonNesting = 200;

// ---- Netlists (network: Netlist::load, Netlist::build) ----

// Files a netlist may include, directly or through other includes. Shared
// fluids, parameter sets and sub-circuit libraries are a handful of files.
inline constexpr int kMaxIncludeFiles = 1000;
// Include chains longer than this are refused (main -> a -> b -> ... ).
inline constexpr int kMaxIncludeDepth = 32;
// Sub-circuit instances nested deeper than this are refused (a strut inside a
// corner inside an axle inside a vehicle is 4 levels).
inline constexpr int kMaxSubcircuitDepth = 16;
// Components of a netlist after its sub-circuit instances are expanded. The
// limit is memory: a netlist whose expansion would need more than this
// machine's physical memory (physical_memory_bytes) is refused before anything
// is expanded, at kBytesPerNetlistComponent per component (the JSON document,
// the expansion, the network and the per-frequency solver together, measured
// on the explicit ladder of bench/ladder_vs_ngspice.py: ~2.0 kB at 3 x 10^5
// components) plus the JSON text the instances generate. Nested instances
// multiply, so a few lines of JSON can ask for 10^16: the counts saturate at
// kMaxNetlistComponents, a bound on the indices (32-bit, KLU's int), not on use.
inline constexpr long kMaxNetlistComponents = 1000000000;
inline constexpr long kBytesPerNetlistComponent = 2000;
// The memory assumed when the machine's cannot be read [bytes].
inline constexpr unsigned long long kAssumedMemoryBytes = 8ull << 30;

// Sections of one lumped Pipe ("segments"): each adds two unknowns and seven
// matrix entries, and the indices are 32-bit (KLU's int): 10^8 sections is
// 2 x 10^8 unknowns, well inside. Below that bound the limit is memory, checked
// against this machine's (physical_memory_bytes) at about
// kBytesPerLumpedSection each (netlist, pattern, values and factors, measured).
inline constexpr long kMaxLumpedPipeSections = 100000000;
inline constexpr long kBytesPerLumpedSection = 600;
// The machine's physical memory [bytes] (sysconf), 0 when unknown.
std::uint64_t physical_memory_bytes();
// physical_memory_bytes(), or kAssumedMemoryBytes when it is unknown.
double usable_memory_bytes();

// ---- Systems (vehicle: System) ----

// Lumped segments per distributed line in a system's lumped realisation
// ("modes": {"lumped_segments": N}). The modes of a vehicle lie below ~30 Hz,
// where a hydraulic line of a few metres (wave speed ~1000 m/s) is far shorter
// than a wavelength: 4 segments are accurate, 1000 are far past convergence,
// and the modal solve is dense (memory ~ (segments x lines)^2).
inline constexpr int kMaxLumpedSegments = 1000;
// Unknowns of the dense modal problem (2 per vehicle DOF plus the lumped
// network's): memory grows as n^2 and time as n^3, ~a minute at this size. A
// vehicle with a HIS circuit at the default 4 segments has about a hundred.
inline constexpr long kMaxModalUnknowns = 2000;

// ---- Sweeps (analysis: sweep/) ----

// Points of one design sweep (the product of the variables' value counts).
// Each point is a random-road response (milliseconds to seconds) and a line
// of the result (~400 bytes): 10^7 points are ~4 GB of results; split a
// larger study into several sweeps.
inline constexpr long kMaxSweepPoints = 10000000;
// Values of one sweep variable (COUNT of START:STOP:COUNT, or a list).
inline constexpr long kMaxSweepValues = 1000000;
// Shards a sweep may be split into (I/N, and the count read from a result file).
inline constexpr long kMaxSweepShards = 1000000;

}  // namespace hydronet
