#pragma once
//! \file run_tool.h
//! \brief What every executable shares: exit codes, the exception-to-exit-code wrapper, the
//! stderr logger and progress renderer, and the flags every tool has (-q, -v, --threads, --ascii).

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "lq/util/progress.h"

namespace lq::cli {

//! Exit status of every tool (documented in each --help).
enum ExitCode : int {
  kSuccess = 0,      //!< success; --help and --version print to stdout
  kStageFailed = 1,  //!< the stage itself failed (solver, no valid result)
  kUsage = 2,        //!< bad command line
  kBadInput = 3,     //!< unreadable, unparsable or invalid input, wrong schema, bad parameter value
  kCannotWrite = 4,  //!< the output cannot be written
};

//! \brief The exit-status paragraph every --help ends with.
std::string exit_status_help();

//! \brief State of one tool run: verbosity, warnings collected for the sidecar, progress.
class ToolContext {
 public:
  explicit ToolContext(std::string tool, std::vector<std::string> argv);
  const std::string& tool() const { return tool_; }
  const std::vector<std::string>& argv() const { return argv_; }

  bool quiet = false;
  int verbose = 0;
  //! The file being processed, prefixed to error messages ("lq-field: error: x.ply: ...").
  std::string current_file;

  //! \brief A human message on stderr (not with -q).
  void info(const std::string& message) const;
  //! \brief A warning on stderr (not with -q), also kept for the sidecar.
  void warn(const std::string& message);
  //! \brief A sign of a broken result that the run's own figures show: on stderr even with -q
  //! (exit 0 would hide it), also kept for the sidecar.
  void warn_result(const std::string& message);
  const std::vector<std::string>& warnings() const { return warnings_; }
  WarningSink warning_sink();
  //! \brief The progress sink: a redrawn line on a TTY, one line per phase otherwise; none with -q.
  Progress progress();

 private:
  std::string tool_;
  std::vector<std::string> argv_;
  std::vector<std::string> warnings_;
  std::string last_phase_;
  int last_percent_ = -1;
};

//! \brief Names `file` in error messages while it lives (e.g. a side input read in the middle of
//! a run) and gives the previous name back when its scope ends normally. Leaving by an exception
//! keeps `file`, so run_tool's message names the file that failed.
class CurrentFile {
 public:
  CurrentFile(ToolContext& ctx, const std::string& file);
  ~CurrentFile();
  CurrentFile(const CurrentFile&) = delete;
  CurrentFile& operator=(const CurrentFile&) = delete;

 private:
  ToolContext& ctx_;
  std::string previous_;
  int exceptions_;
};

//! \brief Refuse NaN and infinities in every floating-point flag (a usage error, exit 2): no
//! numeric flag of any tool has a meaning for them, and comparisons let NaN through silently.
//! \throw CLI::ValidationError.
void check_finite_numbers(const CLI::App& app);

//! \brief Validators of a number flag with a one-line message ("must be >= 0, got -1"); NaN fails.
CLI::Validator non_negative();
CLI::Validator positive();

//! \brief Add -q/--quiet and -v/--verbose (counted) bound to the context.
void add_common_flags(CLI::App& app, ToolContext& ctx);

//! \brief Parse the command line and run `body`, mapping exceptions to exit codes and printing a
//! one-line error "tool: error: file: problem" on stderr. CLI11 parse errors, non-finite numbers
//! and an output that resolves to an input (formats::SameFileError) become exit 2.
int run_tool(CLI::App& app, int argc, char** argv, ToolContext& ctx, const std::function<void()>& body);

}  // namespace lq::cli
