#pragma once
/// @file
/// What the Level-1 and Level-2 trees share.

#include <cstddef>
#include <vector>

namespace dexplan {

/// Backpropagation with mean values: every node from `index` up to the root takes `reward` into the running mean
/// of its value and counts the visit. Node needs `parent` (-1 at the root), `value` and `visits`.
template <class Node>
void BackpropagateMean(std::vector<Node>& nodes, int index, double reward) {
  for (int n = index; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) {
    Node& node = nodes[static_cast<std::size_t>(n)];
    node.value = (node.value * node.visits + reward) / (node.visits + 1);
    ++node.visits;
  }
}

}  // namespace dexplan
