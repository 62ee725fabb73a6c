// The MC growth engine for spherocylinders (3D): one translation unit per shape (mc/growth_engine.hpp).
#include "mc/growth_engine_impl.hpp"
#include "mc/shape_contact.hpp"
#include "shapes/spherocylinder.hpp"

namespace hardpack::mc {

template class GrowthEngine<3, ShapeContact<3, shapes::Spherocylinder>>;

}  // namespace hardpack::mc
