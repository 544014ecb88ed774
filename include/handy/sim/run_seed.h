// The noise seed of each run of a sweep or study: derived from the scenario's sensors.seed and
// the run's index, so that the runs get different noise and a run can be repeated alone with
// the seed its row records.
#pragma once

#include <cstdint>

namespace handy {

/// The seed of run `index` (0, 1, ... in the order of the runs) of a batch whose scenario has
/// the noise seed `seed`: the 32-bit halves of seed and index, low half first, through
/// std::seed_seq, whose algorithm the C++ standard fixes ([rand.util.seedseq]), so every
/// platform and compiler derives the same seeds. Two 32-bit words of its output make the seed.
std::uint64_t RunSeed(std::uint64_t seed, std::uint64_t index);

}  // namespace handy
