#pragma once
// Disjoint sets over 0..n-1 with path halving: the components of level-set bands (topology) and of the sweep's
// clusters, sheets and curve chains.
#include <cstddef>
#include <numeric>
#include <vector>

namespace gsm::mesh {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace gsm::mesh
