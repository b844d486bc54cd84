// The single-shape labelling under constraints, L_i(F0, F1) of thesis 4.5:
// the least-energy proper labelling of one shape's graph in which the
// candidates of F0 are 0 and those of F1 are 1.
//
// It is the single-shape solver used as a black box. The graph is split into
// its independent pieces once (PieceDecomposition.h); the unconstrained
// solution is kept per piece, and a call re-solves only the pieces that hold
// a constrained candidate. Such a piece is solved with its constrained nodes
// turned into fixed groups (merged with the fixed groups and with each other
// where they touch at the same label), by the same piece solver
// (solvePiece), so its energy differs from the piece's by a constant.
#pragma once

#include "LabellingSolver.h"
#include "TopologyGraph.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace toporoot
{

class ConstrainedLabelling
{
public:
  /// `unconstrained`, if given, is a proper labelling of `graph` (per node)
  /// taken as L(∅, ∅) instead of solving (the simplification's own solution,
  /// bridges included); otherwise every piece is solved here.
  ConstrainedLabelling(TopologyGraph graph, const LabellingOptions& options,
    const ProgressRange& progress, const std::vector<uint8_t>* unconstrained = nullptr);

  const TopologyGraph& graph() const { return this->Graph; }

  /// The candidates (free nodes: cuts, fills, bridges), as graph nodes.
  const std::vector<int32_t>& candidates() const { return this->Candidates; }
  int32_t candidateCount() const { return static_cast<int32_t>(this->Candidates.size()); }
  /// Candidate index of a graph node, -1 for kernel and neighbourhood nodes.
  int32_t candidateOfNode(int32_t node) const { return this->CandidateOfNode[node]; }

  /// Labels of the candidates, and the energy of the whole graph, in L(∅, ∅).
  const std::vector<uint8_t>& unconstrainedLabels() const { return this->Unconstrained; }
  Energy unconstrainedEnergy() const { return this->UnconstrainedEnergy; }

  /// L(F0, F1): `constraints` lists (candidate, label). Labels forced by
  /// properness are added first (a 1 forces the higher-ranked neighbours to
  /// 1, a 0 the lower-ranked ones to 0); returns false, leaving the outputs
  /// alone, when that makes a node both 0 and 1 (no proper labelling meets
  /// the constraints). Otherwise `labels` (per candidate) and `energy` (of
  /// the whole graph) are set. The deadline of `budget` is honoured as in
  /// solveLabelling; abort requests throw Aborted.
  ///
  /// `start`, if given, is an earlier result (per candidate) near which to
  /// look: pieces too large to solve exactly are then re-optimised from it,
  /// around their constrained nodes (improveLocally), instead of by a local
  /// search over the whole piece from the unmodified labelling. Small pieces
  /// are solved exactly either way.
  bool solve(const std::vector<std::pair<int32_t, uint8_t>>& constraints,
    const SearchBudget& budget, std::vector<uint8_t>& labels, Energy& energy,
    const std::vector<uint8_t>* start = nullptr) const;

  /// Per graph node, from per-candidate labels (kernel 1, neighbourhood 0).
  std::vector<uint8_t> nodeLabels(const std::vector<uint8_t>& candidateLabels) const;

  /// Whether any constrained solve ran out of its time (then it is not exact).
  bool timeLimitReached() const { return this->TimedOut; }

private:
  Energy pieceEnergy(int32_t piece, const std::vector<uint8_t>& pieceLabels) const;
  struct SolvedPiece
  {
    std::vector<uint8_t> labels; // per free node of the piece
    Energy energy;               // the piece's local energy
    bool exact = false;          // found by exhaustive search
  };
  /// Piece p with the candidates `forced` (-1 free, 0, 1) fixed.
  SolvedPiece solvePieceUnder(int32_t p, const std::vector<int8_t>& forced,
    const SearchBudget& budget, const std::vector<uint8_t>* start) const;

  static constexpr size_t kCacheBytes = size_t(256) << 20;

  TopologyGraph Graph;
  LabellingOptions Options;
  std::vector<Piece> Pieces;
  std::vector<int32_t> Candidates;
  std::vector<int32_t> CandidateOfNode;
  std::vector<int32_t> PieceOfCandidate;
  std::vector<uint8_t> Unconstrained; // per candidate
  std::vector<Energy> UnconstrainedPieceEnergy;
  Energy UnconstrainedEnergy;
  mutable bool TimedOut = false;
  // (piece, its constrained nodes and labels) -> exact solution; at most
  // kCacheBytes, then emptied.
  mutable std::unordered_map<std::string, SolvedPiece> Cache;
  mutable size_t CacheBytes = 0;
};

} // namespace toporoot
