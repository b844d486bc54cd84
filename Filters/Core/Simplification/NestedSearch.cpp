#include "NestedSearch.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace toporoot
{

NestedStrategy nestedStrategyFromName(const std::string& name)
{
  if (name == "propagation")
    return NestedStrategy::Propagation;
  if (name == "optimal")
    return NestedStrategy::Optimal;
  if (name == "beam")
    return NestedStrategy::Beam;
  throw std::invalid_argument(
    "unknown strategy '" + name + "' (expected beam, propagation or optimal)");
}

const char* nestedStrategyName(NestedStrategy strategy)
{
  switch (strategy)
  {
    case NestedStrategy::Propagation:
      return "propagation";
    case NestedStrategy::Optimal:
      return "optimal";
    default:
      return "beam";
  }
}

namespace
{
using Clock = std::chrono::steady_clock;
using Labels = std::shared_ptr<const std::vector<uint8_t>>;
using Constraints = std::vector<std::pair<int32_t, uint8_t>>; // (candidate, label), sorted

Energy add(const Energy& a, const Energy& b)
{
  return Energy{ a.topology + b.topology, a.geometry + b.geometry };
}

struct State
{
  std::vector<Constraints> constraints; // per shape: F0 and F1 together
  std::vector<Labels> labels;           // per shape; unchanged shapes are shared
  std::vector<Energy> shapeEnergy;
  Energy energy;
  int64_t sequence = 0; // creation order: ties go to the older state
  // Overlapping (x of shape i, y of shape i + 1) with L(x) = 1, L(y) = 0, as
  // (i, index in overlaps[i]); set with the labels (see Search::finish).
  std::vector<std::pair<int, size_t>> conflicts;
};

struct WorseFirst // for the priority queue: the top is the least energy
{
  bool operator()(const std::shared_ptr<State>& a, const std::shared_ptr<State>& b) const
  {
    if (b->energy < a->energy)
      return true;
    if (a->energy < b->energy)
      return false;
    return a->sequence > b->sequence;
  }
};

class Search
{
public:
  Search(const NestedLabellingProblem& problem, const NestedSearchOptions& options,
    const ProgressRange& progress)
    : P(problem)
    , Options(options)
    , Progress(progress)
  {
    const size_t n = problem.shapes.size();
    if (n == 0)
      throw std::invalid_argument("the nested search needs at least one shape");
    if (problem.overlaps.size() + 1 != n)
      throw std::invalid_argument("the nested search needs the overlaps of every pair of consecutive shapes");
    this->Forward.resize(n);
    this->Backward.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
      this->Forward[i].assign(static_cast<size_t>(problem.shapes[i]->candidateCount()), {});
      this->Backward[i].assign(static_cast<size_t>(problem.shapes[i]->candidateCount()), {});
    }
    for (size_t i = 0; i + 1 < n; ++i)
      for (const auto& [x, y] : problem.overlaps[i])
      {
        this->Forward[i][x].push_back(y);
        this->Backward[i + 1][y].push_back(x);
      }
    this->Deadline = deadlineAfter(options.timeLimitSeconds);
  }

  NestedSearchResult run()
  {
    NestedSearchResult r;
    std::shared_ptr<State> root = this->unconstrained();
    r.unconstrainedEnergy = root->energy;
    r.initialConflicts = static_cast<int64_t>(root->conflicts.size());
    std::shared_ptr<State> best;
    if (this->Options.strategy == NestedStrategy::Propagation)
      best = this->propagate(r, this->Progress);
    else
      best = this->bestFirst(root, r);
    if (!best)
    {
      r.fellBackToPropagation = true;
      best = this->propagate(r, this->Progress.sub(0.5, 1.0));
    }
    r.energy = best->energy;
    r.shapeEnergy = best->shapeEnergy;
    for (const Labels& l : best->labels)
      r.labels.push_back(*l);
    r.shapeSolves = this->Solves;
    for (const ConstrainedLabelling* shape : this->P.shapes)
      r.shapeTimeLimitReached = r.shapeTimeLimitReached || shape->timeLimitReached();
    this->Progress.update(1.0);
    return r;
  }

private:
  size_t shapeCount() const { return this->P.shapes.size(); }

  bool pastDeadline() const
  {
    this->Progress.checkAbort();
    return Clock::now() > this->Deadline;
  }

  SearchBudget shapeBudget() const
  {
    return searchBudget(this->Options.shapeSolver, this->Progress.sub(0, 0));
  }

  std::shared_ptr<State> unconstrained()
  {
    auto s = std::make_shared<State>();
    const size_t n = this->shapeCount();
    s->constraints.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
      const ConstrainedLabelling& shape = *this->P.shapes[i];
      s->labels.push_back(std::make_shared<const std::vector<uint8_t>>(shape.unconstrainedLabels()));
      s->shapeEnergy.push_back(shape.unconstrainedEnergy());
    }
    this->finish(*s);
    return s;
  }

  // A state whose labels are final: its energy, creation number and conflicts.
  void finish(State& s)
  {
    s.energy = Energy{};
    for (const Energy& e : s.shapeEnergy)
      s.energy = add(s.energy, e);
    s.sequence = this->Sequence++;
    s.conflicts = this->conflicts(s);
  }

  // Solves shape i of `s` under its constraints; false when infeasible.
  bool resolve(State& s, size_t i)
  {
    std::vector<uint8_t> labels;
    Energy energy;
    ++this->Solves;
    // s.labels[i] is still the labelling this state was derived from.
    if (!this->P.shapes[i]->solve(s.constraints[i], this->shapeBudget(), labels, energy, s.labels[i].get()))
      return false;
    s.labels[i] = std::make_shared<const std::vector<uint8_t>>(std::move(labels));
    s.shapeEnergy[i] = energy;
    return true;
  }

  std::vector<std::pair<int, size_t>> conflicts(const State& s) const
  {
    std::vector<std::pair<int, size_t>> out;
    for (size_t i = 0; i + 1 < this->shapeCount(); ++i)
    {
      const std::vector<uint8_t>& a = *s.labels[i];
      const std::vector<uint8_t>& b = *s.labels[i + 1];
      for (size_t k = 0; k < this->P.overlaps[i].size(); ++k)
      {
        const auto& [x, y] = this->P.overlaps[i][k];
        if (a[x] && !b[y])
          out.push_back({ static_cast<int>(i), k });
      }
    }
    return out;
  }

  // z(x) (backward = true: x and the candidates of earlier shapes reachable
  // through chains of overlaps) or o(x) (later shapes), as (shape, candidate).
  std::vector<std::pair<int, int32_t>> reachable(int shape, int32_t x, bool backward) const
  {
    std::vector<std::pair<int, int32_t>> set{ { shape, x } };
    std::vector<int32_t> layer{ x };
    for (int i = shape; !layer.empty();)
    {
      const int next = backward ? i - 1 : i + 1;
      if (next < 0 || next >= static_cast<int>(this->shapeCount()))
        break;
      std::vector<int32_t> found;
      for (int32_t c : layer)
        for (int32_t d : (backward ? this->Backward : this->Forward)[i][c])
          found.push_back(d);
      std::sort(found.begin(), found.end());
      found.erase(std::unique(found.begin(), found.end()), found.end());
      for (int32_t d : found)
        set.push_back({ next, d });
      layer = std::move(found);
      i = next;
    }
    return set;
  }

  // The child of `parent` with `set` constrained to `label`; null when no
  // proper labelling meets the constraints.
  std::shared_ptr<State> child(
    const State& parent, const std::vector<std::pair<int, int32_t>>& set, uint8_t label)
  {
    auto s = std::make_shared<State>(parent);
    std::vector<uint8_t> dirty(this->shapeCount(), 0);
    std::vector<Constraints> added(this->shapeCount());
    for (const auto& [i, c] : set)
      added[i].push_back({ c, label });
    for (size_t i = 0; i < this->shapeCount(); ++i)
    {
      if (added[i].empty())
        continue;
      Constraints merged;
      std::sort(added[i].begin(), added[i].end());
      std::merge(parent.constraints[i].begin(), parent.constraints[i].end(), added[i].begin(),
        added[i].end(), std::back_inserter(merged));
      merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
      for (size_t k = 1; k < merged.size(); ++k)
        if (merged[k].first == merged[k - 1].first)
          return nullptr; // constrained to both labels
      s->constraints[i] = std::move(merged);
      // Shapes whose labels already meet the new constraints keep them.
      for (const auto& [c, l] : added[i])
        dirty[i] = dirty[i] || (*parent.labels[i])[c] != l;
    }
    for (size_t i = 0; i < this->shapeCount(); ++i)
      if (dirty[i] && !this->resolve(*s, i))
        return nullptr;
    this->finish(*s);
    return s;
  }

  // The conflict to split on (4.5.2); see ConflictChoice.
  std::pair<int, size_t> chooseConflict(const State& s) const
  {
    std::pair<int, size_t> best = s.conflicts.front();
    int64_t bestScore = -1;
    for (const auto& [i, k] : s.conflicts)
    {
      const auto& [x, y] = this->P.overlaps[i][k];
      int64_t ones = 0, zeros = 0;
      for (const auto& [j, c] : this->reachable(i, x, true))
        ones += (*s.labels[j])[c] != 0;
      for (const auto& [j, c] : this->reachable(i + 1, y, false))
        zeros += (*s.labels[j])[c] == 0;
      const int64_t difference = std::llabs(ones - zeros);
      const int64_t score = this->Options.conflictChoice == ConflictChoice::LargestDifference
        ? difference
        : INT64_MAX - difference;
      if (score > bestScore)
      {
        bestScore = score;
        best = { i, k };
      }
    }
    return best;
  }

  // Algorithm 1, with the queue bounded to B states for beam search. Returns
  // the first conflict-free state popped, or at the deadline the best
  // conflict-free state created, or null.
  std::shared_ptr<State> bestFirst(const std::shared_ptr<State>& root, NestedSearchResult& r)
  {
    const bool beam = this->Options.strategy == NestedStrategy::Beam;
    if (beam && this->Options.beamWidth < 1)
      throw std::invalid_argument("the beam width must be at least 1");
    const size_t width = beam ? static_cast<size_t>(this->Options.beamWidth) : SIZE_MAX;
    // A vector kept as a heap, so that beam search can drop its worst state.
    std::vector<std::shared_ptr<State>> queue{ root };
    std::shared_ptr<State> bestFree; // best conflict-free state created so far
    const double initial = static_cast<double>(std::max<int64_t>(1, r.initialConflicts));
    double reported = 0;
    while (!queue.empty())
    {
      if (this->pastDeadline())
      {
        r.timeLimitReached = true;
        return bestFree;
      }
      std::pop_heap(queue.begin(), queue.end(), WorseFirst());
      std::shared_ptr<State> s = std::move(queue.back());
      queue.pop_back();
      if (s->conflicts.empty())
        return s;
      reported = std::max(reported, 1.0 - static_cast<double>(s->conflicts.size()) / initial);
      this->Progress.update(0.95 * reported);
      ++r.statesExpanded;
      const auto [i, k] = this->chooseConflict(*s);
      const auto& [x, y] = this->P.overlaps[i][k];
      for (int side = 0; side < 2; ++side)
      {
        std::shared_ptr<State> c = side == 0 ? this->child(*s, this->reachable(i, x, true), 0)
                                             : this->child(*s, this->reachable(i + 1, y, false), 1);
        ++r.statesCreated;
        if (!c)
        {
          ++r.infeasibleStates;
          continue;
        }
        if (c->conflicts.empty() && (!bestFree || c->energy < bestFree->energy))
          bestFree = c;
        queue.push_back(std::move(c));
        std::push_heap(queue.begin(), queue.end(), WorseFirst());
        if (queue.size() > width)
        {
          // Drop the state of highest energy (the youngest among equals).
          auto worst = std::min_element(queue.begin(), queue.end(), WorseFirst());
          queue.erase(worst);
          std::make_heap(queue.begin(), queue.end(), WorseFirst());
        }
      }
    }
    return bestFree;
  }

  // 4.5.1: from every start shape j, L_j unconstrained, then forward
  // (candidates overlapping a 1 of the previous shape forced to 1) and
  // backward (overlapping a 0 of the next shape forced to 0). The least
  // energy wins (the earliest start among equals).
  std::shared_ptr<State> propagate(NestedSearchResult& r, const ProgressRange& progress)
  {
    const int n = static_cast<int>(this->shapeCount());
    std::shared_ptr<State> best;
    for (int j = 0; j < n; ++j)
    {
      std::shared_ptr<State> s = this->unconstrained();
      for (int i = j + 1; i < n; ++i)
      {
        Constraints forced;
        for (int32_t x = 0; x < this->P.shapes[i]->candidateCount(); ++x)
          for (int32_t y : this->Backward[i][x])
            if ((*s->labels[i - 1])[y])
            {
              forced.push_back({ x, 1 });
              break;
            }
        s->constraints[i] = std::move(forced);
        if (!this->resolve(*s, i))
          throw std::logic_error("propagation met constraints it cannot satisfy");
      }
      for (int i = j - 1; i >= 0; --i)
      {
        Constraints forced;
        for (int32_t x = 0; x < this->P.shapes[i]->candidateCount(); ++x)
          for (int32_t y : this->Forward[i][x])
            if (!(*s->labels[i + 1])[y])
            {
              forced.push_back({ x, 0 });
              break;
            }
        s->constraints[i] = std::move(forced);
        if (!this->resolve(*s, i))
          throw std::logic_error("propagation met constraints it cannot satisfy");
      }
      this->finish(*s);
      if (!best || s->energy < best->energy)
      {
        best = s;
        r.bestStart = j;
      }
      progress.update(0.95 * (j + 1) / n);
    }
    return best;
  }

  const NestedLabellingProblem& P;
  NestedSearchOptions Options;
  ProgressRange Progress;
  std::vector<std::vector<std::vector<int32_t>>> Forward;  // [shape][candidate] -> next shape's
  std::vector<std::vector<std::vector<int32_t>>> Backward; // [shape][candidate] -> previous shape's
  Clock::time_point Deadline;
  int64_t Sequence = 0;
  int64_t Solves = 0;
};
} // namespace

NestedSearchResult searchNestedLabelling(const NestedLabellingProblem& problem,
  const NestedSearchOptions& options, const ProgressRange& progress)
{
  return Search(problem, options, progress).run();
}

} // namespace toporoot
