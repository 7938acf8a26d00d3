#pragma once

// Where the bundle adjuster puts each eliminated block (point or line) in its parameter buffer, so that
// Ceres 2.1's threads do not fight over the reduced camera matrix.
//
// Why: Ceres orders the blocks it eliminates by address (ParameterBlockOrdering holds std::set<double*>),
// and its Schur eliminator hands elimination chunk c (one per eliminated block, in that order) to work
// item c mod T of T threads (Ceres 2.1's ParallelFor strides; 2.2 splits into contiguous ranges). Each
// chunk adds its block's contribution to the cells of every pair of cameras that see it, one mutex per
// cell. In id order neighbouring blocks usually see the same cameras, so the two threads locked the same
// cells at the same time and passed their cache lines back and forth: with 2 threads the Schur solve of
// a 150-image, 20,000-point problem took 1.7x as long as with one (0.40 s against 0.23 s in 5
// iterations). Blocks sorted by the lowest image id of their track and dealt out so that work item p
// gets the p-th contiguous run of them see mostly different cameras: 0.17 s.
//
// With one thread nothing is split and the slots are the identity (the ids' order: single-threaded
// solves keep their bits). The slots change only the order of Ceres' floating-point sums: with more than
// one thread that order already varied from run to run (Ceres adds the threads' contributions as they
// come).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace plucker {

// slot[i] for block i (0 ≤ slot < n, a permutation) from key[i] (the lowest image id of its track),
// `threads` ≥ 1 work items, and `first_chunk`, the elimination chunk index of slot 0 (the number of
// eliminated blocks placed before these). With threads ≤ 1 the identity. Otherwise the blocks in
// (key, i) order fill the slots of work item 0, then those of work item 1, and so on, each in
// increasing slot order (work item p owns slots s with (first_chunk + s) mod threads = p).
std::vector<size_t> EliminationSlots(const std::vector<uint32_t>& key, int threads, size_t first_chunk);

}  // namespace plucker
