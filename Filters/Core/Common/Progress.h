// Progress reporting and cancellation for long core computations.
#pragma once

#include <stdexcept>

namespace toporoot
{

/// Receives progress in [0, 1] and is asked, now and then, whether to stop.
/// VTK adapters forward to UpdateProgress / GetAbortExecute; the CLI draws a bar.
class ProgressSink
{
public:
  virtual ~ProgressSink() = default;
  virtual void update(double fraction) = 0;
  virtual bool abortRequested() { return false; }
};

/// Thrown by core algorithms when the sink asked them to stop.
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("computation aborted")
  {
  }
};

/// Maps progress of one phase onto a sub-range of the parent's [0, 1].
class ProgressRange
{
public:
  ProgressRange(ProgressSink* sink, double begin, double end)
    : Sink(sink)
    , Begin(begin)
    , End(end)
  {
  }
  /// The part [a, b] of this phase, as a phase of its own.
  ProgressRange sub(double a, double b) const
  {
    const double w = this->End - this->Begin;
    return ProgressRange(this->Sink, this->Begin + w * a, this->Begin + w * b);
  }

  /// Reports `fraction` of this phase; throws Aborted when asked to stop.
  void update(double fraction) const
  {
    if (!this->Sink)
      return;
    this->checkAbort();
    this->Sink->update(this->Begin + (this->End - this->Begin) * fraction);
  }

  /// Throws Aborted when the sink asks to stop; reports nothing.
  void checkAbort() const
  {
    if (this->Sink && this->Sink->abortRequested())
      throw Aborted();
  }

private:
  ProgressSink* Sink;
  double Begin;
  double End;
};

} // namespace toporoot
