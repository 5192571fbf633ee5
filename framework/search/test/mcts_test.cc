// What the Level-1 and Level-2 trees share (mcts.h): mean-value backpropagation and the best child by value.
#include "mcts.h"

#include <gtest/gtest.h>

namespace dexplan {
namespace {

struct TreeNode {
  int parent = -1;
  std::vector<int> children;
  int visits = 0;
  double value = 0.0;
};

// 0 has the children 1 and 2; 1 has the children 3 and 4.
std::vector<TreeNode> SmallTree() {
  std::vector<TreeNode> nodes(5);
  nodes[0].children = {1, 2};
  nodes[1].parent = 0;
  nodes[1].children = {3, 4};
  nodes[2].parent = 0;
  nodes[3].parent = 1;
  nodes[4].parent = 1;
  return nodes;
}

TEST(BackpropagateMean, CountsEveryVisitUpToTheRootAndAveragesTheRewards) {
  std::vector<TreeNode> nodes = SmallTree();
  BackpropagateMean(nodes, 3, 1.0);
  BackpropagateMean(nodes, 4, 0.0);
  BackpropagateMean(nodes, 2, 0.5);
  BackpropagateMean(nodes, 3, 0.2);
  BackpropagateMean(nodes, 0, 0.3);  // an iteration that ended at the root
  // The root counts every iteration; each node the iterations through it, and the mean of their rewards.
  EXPECT_EQ(nodes[0].visits, 5);
  EXPECT_NEAR(nodes[0].value, (1.0 + 0.0 + 0.5 + 0.2 + 0.3) / 5, 1e-12);
  EXPECT_EQ(nodes[1].visits, 3);
  EXPECT_NEAR(nodes[1].value, (1.0 + 0.0 + 0.2) / 3, 1e-12);
  EXPECT_EQ(nodes[2].visits, 1);
  EXPECT_NEAR(nodes[2].value, 0.5, 1e-12);
  EXPECT_EQ(nodes[3].visits, 2);
  EXPECT_NEAR(nodes[3].value, 0.6, 1e-12);
  EXPECT_EQ(nodes[4].visits, 1);
  EXPECT_NEAR(nodes[4].value, 0.0, 1e-12);
  // The visits of a node are those of its children plus the iterations that ended at it.
  EXPECT_EQ(nodes[1].visits, nodes[3].visits + nodes[4].visits);
  EXPECT_EQ(nodes[0].visits, nodes[1].visits + nodes[2].visits + 1);
}

TEST(BackpropagateMean, StartsFromTheValueANodeAlreadyHas) {
  std::vector<TreeNode> nodes = SmallTree();
  nodes[2].visits = 3;
  nodes[2].value = 0.2;
  nodes[0].visits = 3;
  nodes[0].value = 0.2;
  BackpropagateMean(nodes, 2, 1.0);
  EXPECT_EQ(nodes[2].visits, 4);
  EXPECT_NEAR(nodes[2].value, (3 * 0.2 + 1.0) / 4, 1e-12);
  EXPECT_EQ(nodes[0].visits, 4);
  EXPECT_NEAR(nodes[0].value, (3 * 0.2 + 1.0) / 4, 1e-12);
  EXPECT_EQ(nodes[1].visits, 0);  // not on the way up
}

TEST(BestChildByValue, PicksTheHighestMeanTheFirstOfEqualsAndNoneForALeaf) {
  std::vector<TreeNode> nodes = SmallTree();
  BackpropagateMean(nodes, 3, 0.1);
  BackpropagateMean(nodes, 4, 0.9);
  BackpropagateMean(nodes, 2, 0.4);
  EXPECT_EQ(BestChildByValue(nodes, 1), 4);
  EXPECT_EQ(BestChildByValue(nodes, 0), 1);  // node 1's mean is 0.5 > 0.4
  BackpropagateMean(nodes, 3, 0.0);           // node 1: (0.1 + 0.9 + 0) / 3 = 0.333 < 0.4
  EXPECT_EQ(BestChildByValue(nodes, 0), 2);
  EXPECT_EQ(BestChildByValue(nodes, 3), -1);
  // Not the most visited, the best valued; equal values: the first child.
  std::vector<TreeNode> tied = SmallTree();
  EXPECT_EQ(BestChildByValue(tied, 0), 1);  // all zero
  tied[1].value = tied[2].value = 0.7;
  tied[2].visits = 10;
  EXPECT_EQ(BestChildByValue(tied, 0), 1);
}

}  // namespace
}  // namespace dexplan
