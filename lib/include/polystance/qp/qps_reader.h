#pragma once
/// \file Free-format MPS/QPS reader (spec/qp.md QPS-001 … QPS-004).

#include <stdexcept>
#include <string>

#include "polystance/qp/qp_problem.h"

namespace polystance {

/// A malformed QPS input; what() reads `SOURCE:LINE: reason`.
class QpsParseError : public std::invalid_argument {
 public:
  QpsParseError(const std::string& source, int line, const std::string& reason);
  int line() const { return line_; }

 private:
  int line_;
};

/// Parses QPS text. `source` names the input in error messages. Throws QpsParseError.
QpProblem ParseQps(const std::string& text, const std::string& source = "<qps>");

/// Reads and parses a file. Throws QpsParseError (also for an unreadable file, line 0).
QpProblem ReadQpsFile(const std::string& path);

}  // namespace polystance
