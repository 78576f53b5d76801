#include "libcompute/simulators/sph/sph_fast_step.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper::sph {

namespace {

// Arrays per buffer, as kernels/sph/sph_fast_step.cl numbers them.
constexpr std::size_t kStateArrays = 9;
constexpr std::size_t kFieldArrays = 10;
// Candidates per cluster the lists start with (grown to what a build needs): a lattice at rest
// with h = 1.9 s and skin 0.1 h needs ~130 for 16 lanes (~170 with 0.2 h).
constexpr std::uint32_t kInitialCapacity = 256;
// Fine x cells per row side: a row's candidates then reach at most reach/4 beyond the needed
// interval instead of up to one whole cell (docs/sph.md, "The fast program").
constexpr double kFineCellsPerRow = 4;
// At most this many sort keys (cells), so that the table of cell starts stays below 64 MB;
// larger tanks get fewer fine cells per row (down to one).
constexpr double kMaxKeys = 16777216;
// The rows and the x intervals are made for reach = (h + skin) (1 + margin), so that the
// roundings of x ± reach and of the cell conversion never drop a particle closer than h + skin.
constexpr double kReachMargin = 1e-3;
// Pair distances come from the high parts of the centres while the part they drop, up to
// ulp(x)/2 at the largest |x| of the tank, is below this fraction of h (a jitter of the
// positions far below the discretisation error of SPH); beyond it (tanks far from the origin)
// from the compensated pairs, (hi_i − hi_j) + (lo_i − lo_j), at ~25% more time per step.
constexpr float kHighPartsError = 1e-5f;

}  // namespace

// The sort key's grid over the tank (kernel arguments of sph_fast_keys and sph_fast_candidates).
struct SphFastStep::Grid {
    cl_float4 origin{};
    float inverse_row = 0, inverse_fine = 0;
    std::uint32_t rows_y = 1, rows_z = 1, cells_x = 1;
    float reach = 0;
    std::uint32_t key_bits = 0, key_count = 0;

    Grid(const vp_sph_params& p, float skin_fraction) {
        const double h = p.smoothing_length;
        const double row = h * (1 + skin_fraction) * (1 + kReachMargin);
        reach = static_cast<float>(row);
        origin = p.domain_min;
        origin.s[3] = 0;
        const auto cells = [](double extent, double side) {
            return static_cast<std::uint32_t>(std::clamp(std::ceil(extent / side), 1.0, 1e9));
        };
        rows_y = cells(double(p.domain_max.s[1]) - p.domain_min.s[1], row);
        rows_z = cells(double(p.domain_max.s[2]) - p.domain_min.s[2], row);
        double fine = row / kFineCellsPerRow, keys = 0;
        for (;;) {
            cells_x = cells(double(p.domain_max.s[0]) - p.domain_min.s[0], fine);
            keys = double(cells_x) * rows_y * rows_z;
            if (keys <= kMaxKeys || fine >= row)
                break;
            fine = std::min(row, 2 * fine);
        }
        if (keys > kMaxKeys)
            throw Error("SPH fast step: the tank is " + std::to_string(cells_x) + " x " +
                        std::to_string(rows_y) + " x " + std::to_string(rows_z) +
                        " sort cells of side h + skin, more than 2^24; make h larger or the "
                        "tank smaller");
        key_count = static_cast<std::uint32_t>(keys);
        inverse_row = static_cast<float>(1 / row);
        inverse_fine = static_cast<float>(1 / fine);
        key_bits = static_cast<std::uint32_t>(std::bit_width(std::uint64_t(keys) - 1));
    }
};

SphFastStep::SphFastStep(ComputeContext& context, unsigned width, float skin)
    : context_(context), width_(width), skin_(skin), radix_(context) {
    if (width != 8 && width != 16)
        throw Error("SPH fast step: vector width " + std::to_string(width) +
                    " is not supported (8 or 16)");
    if (!(skin >= 0) || !std::isfinite(skin))
        throw Error("SPH fast step: skin " + std::to_string(skin) + " must be >= 0");
    auto& kernels = context.kernels();
    const auto program = build(false);
    enter_ = kernels.create_kernel(program, "sph_fast_enter");
    keys_kernel_ = kernels.create_kernel(program, "sph_fast_keys");
    gather_ = kernels.create_kernel(program, "sph_fast_gather");
    candidates_kernel_ = kernels.create_kernel(program, "sph_fast_candidates");
    cell_starts_ = kernels.create_kernel(program, "sph_fast_cell_starts");
    create_pair_kernels(program, false);
    leave_ = kernels.create_kernel(program, "sph_fast_leave");
    statistics_ = kernels.create_kernel(program, "sph_fast_statistics");
    status_ = context.buffers().create("sph fast status", 8 * sizeof(vp_uint));  // two slots
}

ProgramId SphFastStep::build(bool compensated) {
    BuildOptions options;
    options.defines.push_back({"VW", std::to_string(width_)});
    options.defines.push_back({"COMPENSATED_PAIRS", compensated ? "1" : "0"});
    return context_.kernels().build_program("sph/sph_fast_step.cl", options);
}

void SphFastStep::create_pair_kernels(ProgramId program, bool compensated) {
    auto& kernels = context_.kernels();
    auto& k = pair_kernels_[compensated ? 1 : 0];
    k.density = kernels.create_kernel(program, "sph_fast_density");
    k.forces = kernels.create_kernel(program, "sph_fast_forces");
    k.forces_surface = kernels.create_kernel(program, "sph_fast_forces_surface");
    k.built = true;
}

bool needs_compensated_pairs(const vp_sph_params& p) {
    float largest = 0;
    for (int a = 0; a < 3; ++a)
        largest = std::max({largest, std::abs(p.domain_min.s[a]), std::abs(p.domain_max.s[a])});
    const float dropped = 0.5f * (std::nextafter(largest, INFINITY) - largest);
    return dropped > kHighPartsError * p.smoothing_length;
}

SphFastStep::~SphFastStep() {
    auto& buffers = context_.buffers();
    for (BufferId id : {state_[0], state_[1], ids_[0], ids_[1], fields_, keys_, values_,
                        candidates_, candidate_counts_, status_, cell_start_}) {
        if (id != kNoBuffer)
            buffers.destroy(id);
    }
}

void SphFastStep::reserve(std::uint32_t count) {
    auto& buffers = context_.buffers();
    clusters_ = (count + width_ - 1) / width_;
    pitch_ = clusters_ * width_;
    const std::size_t floats = std::size_t{pitch_} * sizeof(float);
    ensure_buffer(buffers, state_[0], "sph fast", "state a", kStateArrays * floats);
    ensure_buffer(buffers, state_[1], "sph fast", "state b", kStateArrays * floats);
    ensure_buffer(buffers, ids_[0], "sph fast", "ids a", floats);
    ensure_buffer(buffers, ids_[1], "sph fast", "ids b", floats);
    ensure_buffer(buffers, fields_, "sph fast", "fields", kFieldArrays * floats);
    ensure_buffer(buffers, keys_, "sph fast", "keys", floats);
    ensure_buffer(buffers, values_, "sph fast", "values", floats);
    ensure_buffer(buffers, candidate_counts_, "sph fast", "candidate counts",
                  std::size_t{clusters_} * sizeof(vp_uint));
}

void SphFastStep::enter(const SphFastBinding& binding, const vp_sph_params& params) {
    binding_ = binding;
    entered_ = true;
    stepped_ = false;
    last_params_ = params;
    if (binding.count == 0)
        return;
    reserve(binding.count);
    compensated_ = needs_compensated_pairs(params);
    if (!pair_kernels_[compensated_ ? 1 : 0].built)
        create_pair_kernels(build(compensated_), compensated_);
    auto& buffers = context_.buffers();
    const vp_uint zero = 0;
    buffers.fill(status_, &zero, sizeof(zero), 0, buffers.size(status_));
    buffers.fill(fields_, &zero, sizeof(zero), 0, buffers.size(fields_));
    slot_ = 0;
    current_ = 0;
    ids_current_ = 0;
    auto& kernels = context_.kernels();
    kernels.set_args(enter_, binding.position, binding.position_low, binding.velocity,
                     binding.force, state_[current_], ids_[ids_current_], params, binding.count,
                     pitch_);
    kernels.enqueue_elements(enter_, pitch_, VP_PARTICLE_LOCAL_SIZE);
    sort(params);
}

void SphFastStep::sort(const vp_sph_params& params) {
    const Grid grid(params, skin_);
    const std::uint32_t n = binding_.count;
    auto& kernels = context_.kernels();
    ensure_buffer(context_.buffers(), cell_start_, "sph fast", "cell starts",
                  (std::size_t{grid.key_count} + 1) * sizeof(vp_uint));
    kernels.set_args(keys_kernel_, state_[current_], keys_, values_, grid.origin, grid.inverse_row,
                     grid.inverse_fine, grid.rows_y, grid.rows_z, grid.cells_x, n, pitch_);
    kernels.enqueue_elements(keys_kernel_, n, VP_PARTICLE_LOCAL_SIZE);
    radix_.sort(keys_, values_, n, grid.key_bits);
    kernels.set_args(cell_starts_, keys_, cell_start_, n, grid.key_count);
    kernels.enqueue_elements(cell_starts_, std::size_t{n} + 1, VP_PARTICLE_LOCAL_SIZE);
    kernels.set_args(gather_, values_, state_[current_], state_[1 - current_], ids_[ids_current_],
                     ids_[1 - ids_current_], fields_, n, pitch_);
    kernels.enqueue_elements(gather_, pitch_, VP_PARTICLE_LOCAL_SIZE);
    current_ = 1 - current_;
    ids_current_ = 1 - ids_current_;
    // The candidate lists, rebuilt with more room until every cluster's fits (one read of the
    // counts per sort: the only other synchronisation besides the step's status).
    auto& buffers = context_.buffers();
    if (capacity_ == 0)
        capacity_ = kInitialCapacity;
    for (;;) {
        ensure_buffer(buffers, candidates_, "sph fast", "candidates",
                      std::size_t{clusters_} * capacity_ * sizeof(vp_uint));
        kernels.set_args(candidates_kernel_, keys_, cell_start_, state_[current_], candidates_,
                         candidate_counts_, capacity_, grid.origin, grid.inverse_row,
                         grid.inverse_fine, grid.rows_y, grid.rows_z, grid.cells_x, grid.reach, n,
                         pitch_);
        kernels.enqueue_elements(candidates_kernel_, clusters_, VP_PARTICLE_LOCAL_SIZE);
        const auto counts = buffers.read_all<vp_uint>(candidate_counts_);
        const auto needed = *std::max_element(counts.begin(), counts.begin() + clusters_);
        if (needed <= capacity_)
            break;
        capacity_ = std::max(needed + needed / 4, 2 * capacity_);
    }
    sorted_h_ = params.smoothing_length;
    sort_ = false;
    ++sorts_;
}

std::uint32_t SphFastStep::step(const vp_sph_params& params) {
    if (!entered_)
        throw Error("SPH fast step: step() before enter()");
    ++steps_;
    stepped_ = true;
    last_params_ = params;
    if (binding_.count == 0)
        return 0;
    // The lists hold for the h they were made for (a larger h needs more candidates).
    if (sort_ || params.smoothing_length != sorted_h_)
        sort(params);
    auto& kernels = context_.kernels();
    const auto& pair = pair_kernels_[compensated_ ? 1 : 0];
    kernels.set_args(pair.density, state_[current_], fields_, candidates_, candidate_counts_,
                     capacity_, params, binding_.count, pitch_);
    kernels.enqueue_elements(pair.density, clusters_, VP_PARTICLE_LOCAL_SIZE);
    const KernelId forces = params.surface_tension > 0 ? pair.forces_surface : pair.forces;
    const float half_skin = 0.5f * skin_ * params.smoothing_length;
    kernels.set_args(forces, state_[current_], state_[1 - current_], fields_, candidates_,
                     candidate_counts_, capacity_, status_, vp_uint(slot_), params, half_skin,
                     binding_.count, pitch_);
    kernels.enqueue_elements(forces, clusters_, VP_PARTICLE_LOCAL_SIZE);
    vp_uint status[4];
    context_.buffers().read(status_, std::size_t(slot_) * sizeof(status), status, sizeof(status));
    slot_ = 1 - slot_;
    current_ = 1 - current_;
    sort_ = status[0] != 0;
    broken_ += status[1];
    return status[1];
}

void SphFastStep::leave() {
    if (!entered_ || !stepped_ || binding_.count == 0)
        return;
    // state_[1 - current_] holds x(n+1), v(n+1/2) of the last step, read by its forces.
    auto& kernels = context_.kernels();
    kernels.set_args(leave_, state_[1 - current_], fields_, ids_[ids_current_], binding_.position,
                     binding_.position_low, binding_.velocity, binding_.force, binding_.density,
                     binding_.pressure, last_params_, binding_.count, pitch_);
    kernels.enqueue_elements(leave_, binding_.count, VP_PARTICLE_LOCAL_SIZE);
}

SphFastStatistics SphFastStep::statistics() const {
    SphFastStatistics s;
    s.steps = steps_;
    s.sorts = sorts_;
    s.broken_clusters = broken_;
    if (!entered_ || binding_.count == 0)
        return s;
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    BufferId counts = buffers.create("sph fast statistics", 2 * std::size_t{pitch_} * 4);
    // The positions the next density pass reads (x(n+1)).
    kernels.set_args(statistics_, state_[current_], candidates_, candidate_counts_, capacity_,
                     counts, last_params_, binding_.count, pitch_);
    kernels.enqueue_elements(statistics_, binding_.count, VP_PARTICLE_LOCAL_SIZE);
    const auto values = buffers.read_all<vp_uint>(counts);
    buffers.destroy(counts);
    double candidates = 0, neighbours = 0;
    for (std::uint32_t k = 0; k < binding_.count; ++k) {
        candidates += values[k];
        neighbours += values[pitch_ + k];
        s.max_candidates = std::max(s.max_candidates, values[k]);
        s.max_neighbours = std::max(s.max_neighbours, values[pitch_ + k]);
    }
    s.mean_candidates = candidates / binding_.count;
    s.mean_neighbours = neighbours / binding_.count;
    return s;
}

}  // namespace viper::sph
