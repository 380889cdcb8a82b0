#include <hydronet/network/component.hpp>

namespace hydronet {

void LumpedComponent::stamp(cplx s, Stamp& out) const {
  GCStamp gc(s, out.values(), out.map());
  stamp_gc(gc);
}

}  // namespace hydronet
