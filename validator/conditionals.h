// The preprocessor's conditional groups, followed as far as #include needs them: which lines of
// a shader the preprocessor reads, so that only the #include directives it reads are expanded
// and include guards stop a file from being read twice.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::validator {

class ConditionalGroups {
 public:
  // Defines NAME with `body` as its replacement; a function-like macro (NAME(...)) is known to
  // be defined, but an #if that calls it cannot be evaluated here.
  void define(const std::string& name, std::string body, bool function_like = false);
  void undefine(const std::string& name);
  bool defined(const std::string& name) const { return macros_.contains(name); }

  // Follows one directive (its name, "ifdef", and the text after it). #define and #undef change
  // the macros only where the lines are read; the conditionals are followed everywhere so that
  // their nesting is kept. Other directives are ignored.
  void directive(std::string_view name, std::string_view rest);

  // Whether the preprocessor reads the lines here: every enclosing group is taken.
  bool active() const { return groups_.empty() || groups_.back().active; }

  // The value of an #if or #elif expression, with the macros defined here; nullopt when it cannot
  // be evaluated (a function-like macro, a syntax error), which the caller reads as taken so that
  // an #include under it is not silently dropped.
  std::optional<long long> evaluate(std::string_view expression) const;

 private:
  struct Macro {
    std::string body;
    bool function_like = false;
  };
  struct Group {
    bool outer_active = true;  // the lines around the group are read
    bool taken = false;        // a branch of the group has been taken
    bool active = false;       // the lines of the current branch are read
  };
  bool condition(std::string_view expression) const;

  std::vector<Group> groups_;
  std::map<std::string, Macro, std::less<>> macros_;
};

// Splits "#define NAME(args) body" and "#define NAME body" (the text after "define") into the
// name, whether it takes arguments, and the body; nullopt when no name stands first.
struct MacroDefinition {
  std::string name;
  bool function_like = false;
  std::string body;
};
std::optional<MacroDefinition> parse_macro_definition(std::string_view rest);

}  // namespace shadecheck::validator
