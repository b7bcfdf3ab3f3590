// A JSON document whose one long array is written element by element as the results come, so
// that a command over many files holds none of them: the document is written as
// nlohmann::json's dump(2) would write it whole.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace shadecheck::cli {

class StreamedDocument {
 public:
  // The value that stands for the streamed array in a skeleton document.
  static const nlohmann::json& placeholder();

  // Writes the skeleton up to the placeholder. What comes before it must not depend on the
  // results (a summary, for one, comes after them).
  StreamedDocument(std::ostream& out, const nlohmann::json& skeleton);

  void add(const nlohmann::json& element);

  // Closes the array and writes the rest of `skeleton`, which may now carry the totals.
  void finish(const nlohmann::json& skeleton);

 private:
  std::ostream& out_;
  std::string indent_;  // of the line that holds the array
  bool empty_ = true;
};

}  // namespace shadecheck::cli
