#pragma once
// Ctrl-C during a long analysis (a sweep, a Campbell diagram, a simulation): the step under
// way is finished and the completed ones are kept and written. While an InterruptScope lives,
// SIGINT sets a flag instead of ending the process; the analysis polls `interrupted()` between
// steps. The previous handler is restored when the scope ends.

namespace rotorbeam {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// Whether SIGINT arrived since the scope began.
  bool interrupted() const;

 private:
  void (*previous_)(int);
};

}  // namespace rotorbeam
