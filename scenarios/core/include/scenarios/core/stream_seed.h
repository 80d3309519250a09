// Seeds of the independent random streams of a run. Every system draws its randomness from
// StreamSeed(seed, frame, stream), so a seed's numbers depend on nothing but the seed: seeds can run in
// any order, alone (`testbed run FILE --seed K`) or in other processes, and give the same results.
#pragma once

#include <cstdint>

namespace scenarios::detail {

// SplitMix64 of (seed, frame, stream): independent, reproducible streams per seed, frame and purpose, so that adding
// a draw to one stream never shifts another.
inline uint64_t StreamSeed(int seed, int frame, int stream) {
  uint64_t z = (static_cast<uint64_t>(seed) << 40) ^ (static_cast<uint64_t>(frame) << 8) ^ static_cast<uint64_t>(stream);
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace scenarios::detail
