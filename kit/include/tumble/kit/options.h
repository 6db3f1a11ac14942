// A game's options (the book's exercises), set with `--set NAME=VALUE`. Each game declares its options;
// an unknown name or a value of the wrong kind is an error that names it.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tumble::kit {

/// One option a game understands.
struct OptionSpec {
    enum class Kind { Bool, Int, Float, Choice, String };
    std::string name;
    Kind kind = Kind::Bool;
    std::string defaultValue;         ///< as it would be written after '='
    double min = -1e30;               ///< Int and Float: smallest value allowed
    double max = 1e30;                ///< Int and Float: largest value allowed
    std::vector<std::string> choices; ///< Choice: the values allowed
    std::string help;                 ///< one line for --help and the README
};

class Options {
  public:
    Options() = default;
    explicit Options(std::vector<OptionSpec> specs);

    /// Applies NAME=VALUE pairs in order. False with one line in `error` for an unknown name or a bad value.
    bool Apply(const std::vector<std::pair<std::string, std::string>>& sets, std::string& error);

    /// Values (the default when not set). Asking for an undeclared option gives false / 0 / "".
    bool GetBool(const std::string& name) const;
    int GetInt(const std::string& name) const;
    float GetFloat(const std::string& name) const;
    std::string GetString(const std::string& name) const;

    const std::vector<OptionSpec>& Specs() const { return specs_; }
    /// Help lines, one per option.
    std::string Help() const;

  private:
    const OptionSpec* Find(const std::string& name) const;
    std::vector<OptionSpec> specs_;
    std::map<std::string, std::string> values_;
};

} // namespace tumble::kit
