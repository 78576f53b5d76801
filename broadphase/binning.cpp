#include "broadphase/binning.hpp"

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr std::uint32_t kInitialNeighbourCapacity = 32;
constexpr vp_uint kNoParticle = 0xffffffffu;  // VP_NO_PARTICLE in grid_cells.h
}  // namespace

Binning::Binning(ComputeContext& context, std::string_view name) : context_(context), name_(name) {
    if (name_ != "binning" && name_ != "compound")
        throw Error("Binning: name must be 'binning' or 'compound', not '" + name_ + "'");
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/binning.cl");
    link_ = kernels.create_kernel(program, "binning_link");
    lists_kernel_ = kernels.create_kernel(program, "binning_build_neighbour_lists");
    lists_.capacity = kInitialNeighbourCapacity;
}

Binning::~Binning() {
    release_buffers(context_.buffers(), {heads_, next_, status_, lists_.counts, lists_.neighbours});
}

void Binning::build(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    grid_ = grid_layout(particles.count, settings, name_);
    ++stats_.builds;
    if (particles.count == 0) {
        stats_.max_neighbours = 0;
        return;
    }
    const auto n = std::size_t{particles.count};
    ensure_buffer(buffers, heads_, name_, "cell heads", cell_count(grid_) * sizeof(vp_uint));
    ensure_buffer(buffers, next_, name_, "next", n * sizeof(vp_uint));
    ensure_buffer(buffers, status_, name_, "status", sizeof(vp_grid_status));
    buffers.fill(heads_, &kNoParticle, sizeof(kNoParticle), 0, cell_count(grid_) * sizeof(vp_uint));
    kernels.set_args(link_, particles.position, heads_, next_, grid_);
    kernels.enqueue_elements(link_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    // Linked cells have no capacity; only the lists can overflow (and then grow).
    build_lists_until_complete(buffers, lists_, particles.count, name_, stats_, [&] {
        grid_.neighbour_capacity = lists_.capacity;
        buffers.fill(status_, vp_grid_status{});
        kernels.set_args(lists_kernel_, particles.position, particles.position_low,
                         particles.radius, heads_, next_, lists_.counts, lists_.neighbours, status_,
                         grid_);
        kernels.enqueue_elements(lists_kernel_, particles.count, VP_PARTICLE_LOCAL_SIZE);
        return read_status(buffers, status_);
    });
}

BroadphaseStats Binning::stats() const {
    auto stats = stats_;
    stats.device_bytes = buffer_bytes(context_.buffers(),
                                      {heads_, next_, status_, lists_.counts, lists_.neighbours});
    return stats;
}

}  // namespace viper
