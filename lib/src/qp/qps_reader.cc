// Free-format MPS/QPS reader: sections ROWS, COLUMNS (with MARKER lines), RHS, RANGES, BOUNDS,
// QUADOBJ / QMATRIX, ENDATA. Conventions in spec/qp.md QPS-001 … QPS-004.
#include "polystance/qp/qps_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace polystance {

QpsParseError::QpsParseError(const std::string& source, int line, const std::string& reason)
    : std::invalid_argument(source + ":" + std::to_string(line) + ": " + reason), line_(line) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxDimension = 50'000'000;

enum class Section { kNone, kName, kRows, kColumns, kRhs, kRanges, kBounds, kQuadObj, kQMatrix, kEnd };
enum class RowType { kObjective, kFree, kEqual, kLess, kGreater };

struct Parser {
  std::string source;
  int line = 0;
  QpProblem problem;

  std::vector<RowType> row_types;         // constraint rows only
  std::unordered_map<std::string, int> rows;  // name → constraint index, -1 objective, -2 other free row
  std::string objective_name;
  std::unordered_map<std::string, int> columns;
  std::vector<std::string> column_names;
  std::vector<Eigen::Triplet<double, int>> a_triplets;
  std::set<std::pair<int, int>> a_seen;
  std::vector<double> q;
  std::vector<double> rhs;
  std::vector<bool> rhs_set, range_set;
  std::vector<double> ranges;
  std::vector<double> lb, ub;
  std::vector<bool> lb_set;
  std::map<std::pair<int, int>, double> quad;  // (min, max) index pair → value
  bool saw_objective = false;

  [[noreturn]] void Fail(const std::string& reason) const { throw QpsParseError(source, line, reason); }

  double Number(const std::string& token) const {
    double value = 0.0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (!token.empty() && *first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) {
      // from_chars rejects "Infinity"/"1e+400" forms differently per library: fall back to strtod.
      char* end = nullptr;
      value = std::strtod(token.c_str(), &end);
      if (token.empty() || end != token.c_str() + token.size()) Fail("not a number: '" + token + "'");
    }
    if (std::isnan(value)) Fail("not a number: '" + token + "'");
    return value;
  }

  int Column(const std::string& name) const {
    auto it = columns.find(name);
    if (it == columns.end()) Fail("unknown column '" + name + "'");
    return it->second;
  }

  int Row(const std::string& name) const {
    auto it = rows.find(name);
    if (it == rows.end()) Fail("unknown row '" + name + "'");
    return it->second;
  }

  void AddRow(const std::vector<std::string>& t) {
    if (t.size() != 2) Fail("ROWS entry needs a type and a name");
    if (rows.count(t[1])) Fail("duplicate row '" + t[1] + "'");
    const std::string& type = t[0];
    if (type == "N") {
      if (!saw_objective) {
        saw_objective = true;
        objective_name = t[1];
        rows[t[1]] = -1;
      } else {
        rows[t[1]] = -2;  // further free rows carry no constraint and are dropped
      }
      return;
    }
    RowType rt;
    if (type == "E") rt = RowType::kEqual;
    else if (type == "L") rt = RowType::kLess;
    else if (type == "G") rt = RowType::kGreater;
    else Fail("unknown row type '" + type + "' (expected N, E, L or G)");
    if (static_cast<int>(row_types.size()) >= kMaxDimension) Fail("too many rows");
    rows[t[1]] = static_cast<int>(row_types.size());
    row_types.push_back(rt);
    problem.row_names.push_back(t[1]);
  }

  void AddColumnEntry(int col, const std::string& row_name, const std::string& value_token) {
    const int row = Row(row_name);
    const double value = Number(value_token);
    if (!std::isfinite(value)) Fail("infinite coefficient");
    if (row == -1) {
      q[col] += value;
    } else if (row >= 0) {
      if (!a_seen.insert({row, col}).second) Fail("duplicate entry for row '" + row_name + "'");
      if (value != 0.0) a_triplets.emplace_back(row, col, value);
    }
  }

  bool in_integer_block = false;

  void AddColumns(const std::vector<std::string>& t) {
    if (t.size() >= 3 && (t[1] == "'MARKER'" || t[1] == "MARKER")) {
      const std::string& kind = t.back();
      if (kind == "'INTORG'") in_integer_block = true;
      else if (kind == "'INTEND'") in_integer_block = false;
      else Fail("unknown MARKER '" + kind + "'");
      return;
    }
    if (t.size() != 3 && t.size() != 5) Fail("COLUMNS entry needs: column row value [row value]");
    auto it = columns.find(t[0]);
    int col;
    if (it == columns.end()) {
      if (static_cast<int>(column_names.size()) >= kMaxDimension) Fail("too many columns");
      col = static_cast<int>(column_names.size());
      columns[t[0]] = col;
      column_names.push_back(t[0]);
      q.push_back(0.0);
    } else {
      col = it->second;
    }
    AddColumnEntry(col, t[1], t[2]);
    if (t.size() == 5) AddColumnEntry(col, t[3], t[4]);
  }

  void EnsureRowVectors() {
    const size_t m = row_types.size();
    if (rhs.size() != m) {
      rhs.assign(m, 0.0);
      rhs_set.assign(m, false);
      ranges.assign(m, 0.0);
      range_set.assign(m, false);
    }
    const size_t n = column_names.size();
    if (lb.size() != n) {
      lb.assign(n, 0.0);
      ub.assign(n, kInf);
      lb_set.assign(n, false);
    }
  }

  // RHS and RANGES lines: [set] row value [row value]; an odd token count means a set name.
  void AddRowValues(const std::vector<std::string>& t, bool is_range) {
    size_t start;
    if (t.size() == 2 || t.size() == 4) start = 0;
    else if (t.size() == 3 || t.size() == 5) start = 1;
    else Fail(std::string(is_range ? "RANGES" : "RHS") + " entry needs: [set] row value [row value]");
    for (size_t k = start; k + 1 < t.size(); k += 2) {
      const int row = Row(t[k]);
      const double value = Number(t[k + 1]);
      if (is_range) {
        if (row < 0) Fail("RANGES on the objective or a free row");
        if (range_set[row]) Fail("duplicate RANGES entry for row '" + t[k] + "'");
        if (!std::isfinite(value)) Fail("infinite range");
        range_set[row] = true;
        ranges[row] = value;
      } else if (row == -1) {
        // The objective constant is the negated RHS of the objective row; it must be finite (an
        // overflowing 1e3099 reached ValidateQpProblem as r = inf: found by fuzzing).
        if (!std::isfinite(value)) Fail("infinite objective constant in RHS");
        problem.r = -value;
      } else if (row >= 0) {
        if (rhs_set[row]) Fail("duplicate RHS entry for row '" + t[k] + "'");
        rhs_set[row] = true;
        rhs[row] = value;
      }
    }
  }

  void AddBound(const std::vector<std::string>& t) {
    if (t.empty()) Fail("empty BOUNDS entry");
    const std::string& type = t[0];
    const bool needs_value = !(type == "FR" || type == "MI" || type == "PL" || type == "BV");
    size_t col_index;
    if (needs_value) {
      if (t.size() == 4) col_index = 2;
      else if (t.size() == 3) col_index = 1;
      else Fail("BOUNDS " + type + " entry needs: type [set] column value");
    } else {
      if (t.size() == 3) col_index = 2;
      else if (t.size() == 2) col_index = 1;
      else if (t.size() == 4 && type == "BV") col_index = 2;  // some writers add a value to BV
      else Fail("BOUNDS " + type + " entry needs: type [set] column");
    }
    const int col = Column(t[col_index]);
    const double value = needs_value ? Number(t[col_index + 1]) : 0.0;
    if (type == "UP" || type == "UI") {
      if (value == -kInf) Fail("upper bound -infinity");
      ub[col] = value;
      if (value < 0.0 && !lb_set[col] && lb[col] == 0.0) lb[col] = -kInf;  // MPS convention
    } else if (type == "LO" || type == "LI") {
      if (value == kInf) Fail("lower bound +infinity");
      lb[col] = value;
      lb_set[col] = true;
    } else if (type == "FX") {
      if (!std::isfinite(value)) Fail("FX bound must be finite");
      lb[col] = ub[col] = value;
      lb_set[col] = true;
    } else if (type == "FR") {
      lb[col] = -kInf;
      ub[col] = kInf;
      lb_set[col] = true;
    } else if (type == "MI") {
      lb[col] = -kInf;
      lb_set[col] = true;
    } else if (type == "PL") {
      ub[col] = kInf;
    } else if (type == "BV") {
      lb[col] = 0.0;
      ub[col] = 1.0;
      lb_set[col] = true;
    } else {
      Fail("unknown bound type '" + type + "' (expected UP, LO, FX, FR, MI, PL, BV)");
    }
  }

  void AddQuad(const std::vector<std::string>& t, bool full_matrix) {
    if (t.size() != 3) Fail(std::string(full_matrix ? "QMATRIX" : "QUADOBJ") + " entry needs: column column value");
    const int i = Column(t[0]);
    const int j = Column(t[1]);
    const double value = Number(t[2]);
    if (!std::isfinite(value)) Fail("infinite quadratic coefficient");
    const std::pair<int, int> key{std::min(i, j), std::max(i, j)};
    auto it = quad.find(key);
    if (full_matrix && i != j) {
      // QMATRIX lists both (i, j) and (j, i): the second must repeat the first.
      if (it == quad.end()) {
        quad[key] = value;
        qmatrix_pending.insert({i, j});
      } else if (qmatrix_pending.erase({j, i})) {
        if (it->second != value) Fail("QMATRIX is not symmetric at (" + t[0] + ", " + t[1] + ")");
      } else {
        Fail("duplicate QMATRIX entry (" + t[0] + ", " + t[1] + ")");
      }
      return;
    }
    if (it != quad.end()) Fail("duplicate quadratic entry (" + t[0] + ", " + t[1] + ")");
    quad[key] = value;
  }
  std::set<std::pair<int, int>> qmatrix_pending;

  QpProblem Finish() {
    const int m = static_cast<int>(row_types.size());
    const int n = static_cast<int>(column_names.size());
    problem.column_names = column_names;
    problem.q = Eigen::Map<Eigen::VectorXd>(q.data(), n);
    problem.A.resize(m, n);
    problem.A.setFromTriplets(a_triplets.begin(), a_triplets.end());
    problem.A.makeCompressed();
    problem.l.resize(m);
    problem.u.resize(m);
    for (int i = 0; i < m; ++i) {
      const double b = rhs[i];
      const double range = ranges[i];
      switch (row_types[i]) {
        case RowType::kEqual:
          problem.l[i] = problem.u[i] = b;
          if (range_set[i]) {
            if (range > 0) problem.u[i] = b + range;
            else problem.l[i] = b + range;
          }
          break;
        case RowType::kLess:
          problem.l[i] = range_set[i] ? b - std::abs(range) : -kInf;
          problem.u[i] = b;
          break;
        case RowType::kGreater:
          problem.l[i] = b;
          problem.u[i] = range_set[i] ? b + std::abs(range) : kInf;
          break;
        default:
          break;
      }
      if (problem.l[i] == kInf || problem.u[i] == -kInf) {
        line = 0;
        Fail("row '" + problem.row_names[i] + "' has an infinite right-hand side of the wrong sign");
      }
    }
    problem.lb = Eigen::Map<Eigen::VectorXd>(lb.data(), n);
    problem.ub = Eigen::Map<Eigen::VectorXd>(ub.data(), n);
    std::vector<Eigen::Triplet<double, int>> p_triplets;
    for (const auto& [key, value] : quad)
      if (value != 0.0) p_triplets.emplace_back(key.first, key.second, value);
    problem.P.resize(n, n);
    problem.P.setFromTriplets(p_triplets.begin(), p_triplets.end());
    problem.P.makeCompressed();
    return std::move(problem);
  }

  QpProblem Parse(const std::string& text) {
    Section section = Section::kNone;
    bool ended = false;
    std::istringstream in(text);
    std::string raw;
    while (std::getline(in, raw)) {
      ++line;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      for (char c : raw)
        if (c == '\0' || (static_cast<unsigned char>(c) < 32 && c != '\t')) Fail("control character in line");
      if (raw.empty() || raw[0] == '*') continue;
      std::vector<std::string> tokens;
      {
        std::istringstream words(raw);
        std::string word;
        while (words >> word) tokens.push_back(word);
      }
      if (tokens.empty()) continue;
      if (ended) Fail("content after ENDATA");
      const bool header = raw[0] != ' ' && raw[0] != '\t';
      if (header) {
        const std::string& name = tokens[0];
        if (name == "NAME") {
          if (section != Section::kNone) Fail("NAME must come first");
          problem.name = tokens.size() > 1 ? tokens[1] : "";
          section = Section::kName;
        } else if (name == "ROWS") {
          if (section != Section::kNone && section != Section::kName) Fail("ROWS out of order");
          section = Section::kRows;
        } else if (name == "COLUMNS") {
          if (section != Section::kRows) Fail("COLUMNS must follow ROWS");
          if (!saw_objective) Fail("ROWS has no objective (N) row");
          section = Section::kColumns;
        } else if (name == "RHS" || name == "RANGES" || name == "BOUNDS" || name == "QUADOBJ" ||
                   name == "QMATRIX" || name == "ENDATA") {
          if (section == Section::kNone || section == Section::kName || section == Section::kRows)
            Fail(name + " before COLUMNS");
          EnsureRowVectors();
          if (name == "RHS") section = Section::kRhs;
          else if (name == "RANGES") section = Section::kRanges;
          else if (name == "BOUNDS") section = Section::kBounds;
          else if (name == "QUADOBJ") section = Section::kQuadObj;
          else if (name == "QMATRIX") section = Section::kQMatrix;
          else { section = Section::kEnd; ended = true; }
        } else {
          Fail("unknown section '" + name + "'");
        }
        if (name != "NAME" && tokens.size() > 1 && name != "RHS" && name != "RANGES" && name != "BOUNDS")
          Fail("unexpected text after section name " + name);
        continue;
      }
      switch (section) {
        case Section::kRows: AddRow(tokens); break;
        case Section::kColumns: AddColumns(tokens); break;
        case Section::kRhs: AddRowValues(tokens, false); break;
        case Section::kRanges: AddRowValues(tokens, true); break;
        case Section::kBounds: AddBound(tokens); break;
        case Section::kQuadObj: AddQuad(tokens, false); break;
        case Section::kQMatrix: AddQuad(tokens, true); break;
        default: Fail("data line outside a section");
      }
    }
    if (!ended) Fail("missing ENDATA");
    if (!qmatrix_pending.empty()) {
      line = 0;
      Fail("QMATRIX lists (" + column_names[qmatrix_pending.begin()->first] + ", " +
           column_names[qmatrix_pending.begin()->second] + ") without its transpose");
    }
    return Finish();
  }
};

}  // namespace

QpProblem ParseQps(const std::string& text, const std::string& source) {
  Parser parser;
  parser.source = source;
  return parser.Parse(text);
}

QpProblem ReadQpsFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw QpsParseError(path, 0, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseQps(buffer.str(), path);
}

}  // namespace polystance
