/* Counter-based random numbers: a draw is a pure function of (seed, key, stream), so a cell's division
 * angle does not depend on how many threads ran or in what order other cells divided (SPEC section 6).
 * The mixing function is SplitMix64's finaliser (Steele, Lea & Flood 2014), applied to a Weyl sequence
 * over the three words; it passes BigCrush as a counter-based generator. Streams that need no such
 * independence (medium placement) use GSL's generators instead. */
#include "sim.h"

static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double col_rng_uniform(uint64_t seed, uint64_t key, uint64_t stream)
{
    const uint64_t golden = 0x9e3779b97f4a7c15ULL;
    uint64_t h = mix64(seed + golden);
    h = mix64(h ^ (key + 2 * golden));
    h = mix64(h ^ (stream + 3 * golden));
    return (double)(h >> 11) * 0x1.0p-53; /* 53 random bits in [0, 1) */
}
