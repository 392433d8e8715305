#pragma once
// Formulas in scene files (initial fields, later motion laws), parsed once at load with
// muparser. A formula that does not parse is an InputError naming the position of the problem.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mu {
class Parser;
}

namespace impulse::scene {

class Expression {
 public:
  // `variables` are the names the formula may use (e.g. {"x", "y"}), bound in that order by
  // evaluate(); `constants` are fixed named values.
  Expression(const std::string& text, const std::vector<std::string>& variables,
             const std::map<std::string, double>& constants, const std::string& file, const std::string& path);
  ~Expression();
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  // Not thread-safe: the variables live in this object.
  double evaluate(std::span<const double> values) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;
  std::unique_ptr<double[]> variables_;
  std::size_t variable_count_;
};

using SharedExpression = std::shared_ptr<const Expression>;

}  // namespace impulse::scene
