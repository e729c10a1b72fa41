// One bounded YAML document (sim/yaml_document.h).
#include "sim/yaml_document.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <string>

#include "sim/scenario_field.h"
#include "sim/scenario_file.h"

namespace herdbench::scenario_reading {
namespace {

[[noreturn]] void ThrowYamlError(const YAML::Exception& e,
                                 const std::string& source) {
  std::string where;
  if (!e.mark.is_null()) {
    where = "line " + std::to_string(e.mark.line + 1) + ", column " +
            std::to_string(e.mark.column + 1) + ": ";
  }
  throw ScenarioError(source, "", where + "invalid YAML: " + Quote(e.msg));
}

/// Counts documents through the event parser, at most two, and notices a
/// document that consumed nothing: yaml-cpp 0.7.0 hands out empty documents
/// forever (without reading further) when a document starts with a token
/// it cannot place, such as a ',' at the top level.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { Event(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Event(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Event(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Event(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&,
                       YAML::anchor_t, YAML::EmitterStyle::value) override {
    Event(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Event(mark);
  }
  void OnMapEnd() override {}

  /// Starts a document; the previous one's last event is kept to compare.
  void NextDocument() {
    previous_ = last_;
    last_ = YAML::Mark::null_mark();
  }
  /// True when the document just read produced only events at the place the
  /// previous one ended.
  bool Stuck() const {
    return !previous_.is_null() && !last_.is_null() &&
           last_.pos == previous_.pos;
  }
  YAML::Mark last() const { return last_; }

 private:
  void Event(const YAML::Mark& mark) { last_ = mark; }
  YAML::Mark previous_ = YAML::Mark::null_mark();
  YAML::Mark last_ = YAML::Mark::null_mark();
};

}  // namespace

/// One YAML document, bounded: the text size is checked first, documents
/// are counted without building them, and only the first is loaded.
YAML::Node LoadDocument(const std::string& text, const std::string& source) {
  if (text.size() > kMaxScenarioFileBytes) {
    throw ScenarioError(source, "",
                        "the file is larger than " +
                            std::to_string(kMaxScenarioFileBytes) +
                            " bytes, the most a scenario file may have");
  }
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    int documents = 0;
    while (documents < 2) {
      counter.NextDocument();
      if (!parser.HandleNextDocument(counter)) break;
      if (counter.Stuck()) {
        const YAML::Mark at = counter.last();
        throw ScenarioError(
            source, "",
            "line " + std::to_string(at.line + 1) + ", column " +
                std::to_string(at.column + 1) +
                ": invalid YAML: unexpected text at the top level (such as a "
                "stray ','); expected a map of scenario fields");
      }
      ++documents;
    }
    if (documents > 1) {
      throw ScenarioError(
          source, "",
          "the file holds more than one YAML document (separated by '---'); "
          "a scenario file holds one");
    }
    return documents == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ThrowYamlError(e, source);
  }
}

}  // namespace herdbench::scenario_reading
