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

/// The child of `index` with the highest mean value (the first of equals), or -1 when it has none. Node needs
/// `children` and `value`.
template <class Node>
int BestChildByValue(const std::vector<Node>& nodes, int index) {
  int best = -1;
  double best_value = -1.0;
  for (int c : nodes[static_cast<std::size_t>(index)].children) {
    if (nodes[static_cast<std::size_t>(c)].value > best_value) {
      best_value = nodes[static_cast<std::size_t>(c)].value;
      best = c;
    }
  }
  return best;
}

}  // namespace dexplan
