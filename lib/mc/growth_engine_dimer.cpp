// The MC growth engine for rigid dimers (2D and 3D): one translation unit per shape (mc/growth_engine.hpp).
#include "mc/growth_engine_impl.hpp"
#include "mc/shape_contact.hpp"
#include "shapes/dimer.hpp"

namespace hardpack::mc {

template class GrowthEngine<2, ShapeContact<2, shapes::Dimer<2>>>;
template class GrowthEngine<3, ShapeContact<3, shapes::Dimer<3>>>;

}  // namespace hardpack::mc
