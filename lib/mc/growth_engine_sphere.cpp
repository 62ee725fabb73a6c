// The MC growth engine for disks and spheres, with their squared-ratio rule: one translation unit per shape (mc/growth_engine.hpp).
#include "mc/growth_engine_impl.hpp"
#include "mc/sphere_contact.hpp"

namespace hardpack::mc {

template class GrowthEngine<2, SphereContact<2>>;
template class GrowthEngine<3, SphereContact<3>>;

}  // namespace hardpack::mc
