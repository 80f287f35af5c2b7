// What `--compare` and `--self-check` do with each pair's outcome: its line (and the fields of
// what drew the pictures that differ) on standard output, its heat map under --diff, its
// images and row under --report; the report's files at the end.
#pragma once

#include <string>
#include <vector>

#include "compare/pairs.hpp"
#include "compare/report.hpp"

namespace crystals {

class Log;
struct Options;

class CompareOutputs {
  public:
    // Creates the --diff and --report folders; throws crystals::Error when it cannot.
    CompareOutputs(const Options& o, std::string expectedLabel, std::string actualLabel);

    // Prints, writes the heat map and the report's images, and keeps the row.
    void add(compare::Outcome outcome);
    size_t failed() const { return failed_; }
    size_t count() const { return count_; }
    // Writes the report's page, results.json and junit.xml (when --report), logged.
    void finish(const Log& log);

  private:
    const Options* o_;
    std::string expected_, actual_;
    std::vector<compare::ReportRow> rows_;
    size_t failed_ = 0, count_ = 0;
};

}  // namespace crystals
