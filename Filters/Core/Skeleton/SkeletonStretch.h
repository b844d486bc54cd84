// The direction and thickness of a skeleton branch next to a junction,
// measured where they are the branch's own: outside the junction's ball,
// where the skeleton no longer measures the parent.
#pragma once

#include "RootSkeleton.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace toporoot
{

/// The median of `v` (0 when empty).
inline double medianOf(std::vector<double> v)
{
  if (v.empty())
    return 0;
  const size_t half = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half), v.end());
  return v[half];
}

/// The median length of the skeleton's polyline edges: its point spacing.
inline double medianEdgeLength(const RootSkeleton& s)
{
  std::vector<double> lengths;
  for (const auto& line : s.polylines)
    for (size_t i = 1; i < line.size(); ++i)
      lengths.push_back(distance(s.points[line[i - 1]], s.points[line[i]]));
  return medianOf(std::move(lengths));
}

struct Stretch
{
  Point3 direction{ 0, 0, 0 }; // unit chord, away from the junction
  double radius = 0;           // median
};

/// Points visited one by one away from a junction at `centre`: those inside
/// its ball (radius `ball`) are passed over; the stretch runs from the first
/// point outside it for `length` of polyline, then `done` turns true.
class StretchWalk
{
public:
  StretchWalk(const RootSkeleton& s, const Point3& centre, double ball, double length)
    : S(s)
    , Centre(centre)
    , Ball(ball)
    , Length(length)
  {
  }

  void visit(int32_t q)
  {
    if (this->Near < 0)
    {
      this->Inside.push_back(this->S.radius[q]);
      this->Last = q;
      if (distance(this->S.points[q], this->Centre) > this->Ball)
      {
        this->Near = q;
        this->Radii.push_back(this->S.radius[q]);
      }
      return;
    }
    this->Along += distance(this->S.points[this->Last], this->S.points[q]);
    this->Last = q;
    this->Radii.push_back(this->S.radius[q]);
    this->Done = this->Along >= this->Length;
  }
  bool done() const { return this->Done; }

  /// The chord of the stretch so far (from the centre while the stretch has
  /// a single point).
  Point3 heading() const
  {
    if (this->Last < 0)
      return { 0, 0, 0 };
    const Point3& from = this->Near >= 0 && this->Near != this->Last ? this->S.points[this->Near] : this->Centre;
    return unit(subtract(this->S.points[this->Last], from));
  }

  /// The heading and the median radius of the stretch (of the points inside
  /// the ball when none lies outside).
  Stretch result() const
  {
    Stretch st;
    st.direction = this->heading();
    st.radius = medianOf(this->Radii.empty() ? this->Inside : this->Radii);
    return st;
  }

private:
  const RootSkeleton& S;
  Point3 Centre;
  double Ball, Length;
  int32_t Near = -1, Last = -1;
  double Along = 0;
  std::vector<double> Radii, Inside;
  bool Done = false;
};

} // namespace toporoot
