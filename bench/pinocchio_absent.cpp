// Stands in for pinocchio_peer.cpp when the benchmark is built without Pinocchio.
#include "peer.hpp"

namespace marionette::bench {

std::unique_ptr<Peer> make_pinocchio(const ChainSpec&) {
  return nullptr;
}

}  // namespace marionette::bench
