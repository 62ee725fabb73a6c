// The MC growth engine for ellipses (2D): one translation unit per shape (mc/growth_engine.hpp).
#include "mc/growth_engine_impl.hpp"
#include "mc/shape_contact.hpp"
#include "shapes/ellipse.hpp"

namespace hardpack::mc {

template class GrowthEngine<2, ShapeContact<2, shapes::Ellipse>>;

}  // namespace hardpack::mc
