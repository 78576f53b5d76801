// generators.hpp — initial sphere arrangements for DEM scenes.
//
// Pure geometry, independent of JSON and of the data model, so each generator is tested on its
// own: the scene loader (scene.hpp) turns the results into spheres of a data set.
//
//   cubic_lattice            centres on a simple cubic grid of a given spacing
//   hexagonal_close_packing  ABAB-stacked close-packed layers (stacked along +y, the "up" of the
//                            default gravity): every sphere touches 12 neighbours at the distance
//   random_fill              random non-overlapping insertion (thesis §6.6): random positions in
//                            the region, keep the first without overlap; after max_tries take the
//                            try of minimum overlap and count it
//
// Every generator keeps whole spheres inside its region: centres lie in
// [min + margin, max − margin] with margin the largest radius. Lattices start at min + margin.
// Randomness is deterministic for a seed on every platform: std::mt19937_64 (whose output the
// C++ standard fixes) with our own mapping to doubles, not std::uniform_real_distribution
// (whose output is implementation-defined).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <span>
#include <unordered_map>
#include <vector>

namespace viper::scene {

using Double3 = std::array<double, 3>;

// The most spheres one generator may create (a typo such as spacing 1e-6 would otherwise try to
// allocate billions).
inline constexpr std::size_t kMaxGeneratedSpheres = 100'000'000;

struct Region {
    Double3 min{};
    Double3 max{};
};

struct Ball {
    Double3 centre{};
    double radius = 0;
};

// Deterministic random numbers: the same seed gives the same sequence everywhere.
class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    // An independent stream for one purpose (radii, positions, velocities) of one seed, so
    // changing e.g. the velocity jitter does not move the spheres.
    static Random stream(std::uint64_t seed, std::uint64_t purpose);

    std::uint64_t next() { return engine_(); }
    double uniform();                    // [0, 1), 53 random bits
    double uniform(double a, double b);  // [a, b); a when a == b

  private:
    std::mt19937_64 engine_;
};

// Radii uniform in [min, max] (min == max: monodisperse). Samples are rounded to float, the
// precision the data set stores, so overlap checks see the radii the simulation will see.
struct RadiusRange {
    double min = 0.5;
    double max = 0.5;
    double sample(Random& random) const;
    // The largest radius sample() returns: max, or the float it rounds to when that is larger
    // (0.3 becomes 0.300000012).
    double largest() const;
};

// Lattice centres in x-fastest, then z, then y order (layers of constant y from the bottom up,
// so a count below the lattice size fills the lowest layers first). At most `max_count` points.
// `margin` is the largest sphere radius (plus any position jitter).
std::vector<Double3> cubic_lattice(const Region& region, double spacing, double margin,
                                   std::size_t max_count = kMaxGeneratedSpheres);
// Close-packed layers with nearest-neighbour distance `distance` (2R for touching spheres):
// layer k at y = k √(2/3) d, rows along z √3/2 d apart, x spacing d; odd rows shift x by d/2,
// odd layers shift x by d/2 and z by d/(2√3) (ABAB, hexagonal close packing).
std::vector<Double3> hexagonal_close_packing(const Region& region, double distance, double margin,
                                             std::size_t max_count = kMaxGeneratedSpheres);
// Both lattices throw Error when the region holds no sphere, or when it would hold more than
// kMaxGeneratedSpheres and max_count does not limit them.

// How many points the lattices above would make without a max_count (no allocation: for the
// memory check before generating). A double, as a typo can ask for more than 2^64; the close
// packing's is an upper bound (alternate rows may hold one point fewer). 0 when none fit.
double cubic_lattice_size(const Region& region, double spacing, double margin);
double hexagonal_close_packing_size(const Region& region, double distance, double margin);

// Uniform hash grid of balls for overlap queries (cells of the largest diameter, 27-cell
// neighbourhood), so inserting n spheres costs O(n) instead of O(n²).
class OverlapGrid {
  public:
    // `max_radius`: no ball inserted or queried may be larger.
    explicit OverlapGrid(double max_radius);
    void insert(const Ball& ball);
    std::size_t size() const { return balls_.size(); }
    // The largest overlap r + r_j − |c − c_j| with any stored ball, or a negative number when it
    // touches none. Stops early and returns a value > `stop_above` once one exceeds it.
    double max_overlap(const Ball& ball, double stop_above = 1e300) const;
    // The deepest contact with a stored ball relative to the smaller radius, ξ / min(R, R_j),
    // the measure of the DEM's overlap guard (docs/dem.md).
    struct Contact {
        double ratio = -1;        // largest ξ / min(R, R_j); negative when touching none
        std::size_t index = 0;    // the stored ball (insertion order) of that contact
        bool coincident = false;  // some stored centre lies within 1e-9 min(R, R_j) of it
    };
    Contact deepest(const Ball& ball) const;
    const Ball& ball(std::size_t index) const { return balls_[index]; }

  private:
    std::uint64_t key(const Double3& centre) const;
    std::array<std::int64_t, 3> cell(const Double3& centre) const;
    static std::uint64_t cell_key(const std::array<std::int64_t, 3>& cell);
    // Calls visit(index, distance) for every ball in the 27 cells around `ball` until it
    // returns false.
    template <typename Visit>
    void for_each_near(const Ball& ball, Visit&& visit) const;

    double cell_size_;
    std::vector<Ball> balls_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

struct FillResult {
    std::vector<Ball> balls;
    std::size_t placed_with_overlap = 0;  // placed after max_tries at their minimum overlap
    double max_overlap = 0;               // the largest overlap accepted (0 if none)
    std::size_t tries = 0;                // random positions drawn in total
};

struct FillOptions {
    // The deepest overlap a sphere may be placed with, ξ / min(R, R_j). Past max_tries the fill
    // keeps drawing until a try is within it (up to extra_tries more) and throws Error if none
    // is. Coincident centres are never accepted, whatever the limit.
    double max_overlap_ratio = std::numeric_limits<double>::infinity();
    std::size_t extra_tries = 10'000;
    // Called after each sphere with the number placed so far (for progress reports).
    std::function<void(std::size_t placed)> on_placed;
};

// Random insertion of `count` spheres with radii from `radii` (thesis §6.6): each sphere draws
// up to `max_tries` (≥ 1) uniform positions with the sphere inside `region` and takes the first
// that overlaps neither `existing` spheres nor those placed before it; if none is free it takes
// the position whose largest overlap is smallest (within options' limit). Throws Error when the
// region is narrower than a diameter.
FillResult random_fill(const Region& region, std::size_t count, const RadiusRange& radii,
                       std::size_t max_tries, std::uint64_t seed,
                       std::span<const Ball> existing = {}, const FillOptions& options = {});

}  // namespace viper::scene
