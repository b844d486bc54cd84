// Disjoint sets over 0..n-1 with path halving; the smaller index becomes the root.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace toporoot
{

class UnionFind
{
public:
  explicit UnionFind(size_t n = 0) { this->reset(n); }
  void reset(size_t n)
  {
    this->Parent.resize(n);
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int32_t find(int32_t a)
  {
    while (this->Parent[a] != a)
    {
      this->Parent[a] = this->Parent[this->Parent[a]];
      a = this->Parent[a];
    }
    return a;
  }
  /// True when a and b were in different sets.
  bool unite(int32_t a, int32_t b)
  {
    a = this->find(a);
    b = this->find(b);
    if (a == b)
      return false;
    if (a < b)
      this->Parent[b] = a;
    else
      this->Parent[a] = b;
    return true;
  }
  size_t size() const { return this->Parent.size(); }

private:
  std::vector<int32_t> Parent;
};

} // namespace toporoot
