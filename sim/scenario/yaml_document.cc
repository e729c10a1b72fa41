// One bounded YAML document (sim/scenario/yaml_document.h).
#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <string>

#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/scenario/yaml_document.h>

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

/// "line L, column C" of byte `at` of `text` (lines end at '\n').
std::string Position(const std::string& text, std::size_t at) {
  std::size_t line = 1, line_start = 0;
  for (std::size_t k = 0; k < at; ++k) {
    if (text[k] == '\n') {
      ++line;
      line_start = k + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " +
         std::to_string(at - line_start + 1);
}

/// Refuses the two things yaml-cpp 0.7.0 misreports: a NUL byte (it reads
/// on and complains about a later escape) and a carriage return not
/// followed by a line feed (it does not take CR alone as a line break, so a
/// file with CR-only line endings is one long line).
void CheckPlainText(const std::string& text, const std::string& source) {
  const std::size_t nul = text.find('\0');
  const std::size_t cr = [&text] {
    for (std::size_t k = text.find('\r'); k != std::string::npos;
         k = text.find('\r', k + 1)) {
      if (k + 1 == text.size() || text[k + 1] != '\n') return k;
    }
    return std::string::npos;
  }();
  if (nul != std::string::npos && (cr == std::string::npos || nul < cr)) {
    throw ScenarioError(source, "",
                        Position(text, nul) +
                            ": the text holds a NUL byte (\\x00); a "
                            "scenario is YAML text, which has none");
  }
  if (cr != std::string::npos) {
    throw ScenarioError(
        source, "",
        Position(text, cr) +
            ": a carriage return (CR, \\r) without a line feed after it: "
            "CR-only line endings are not supported; save the file with LF "
            "(or CR LF) line endings");
  }
}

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
  CheckPlainText(text, source);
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
