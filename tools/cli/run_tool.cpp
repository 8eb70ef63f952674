#include "cli/run_tool.h"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "lq/formats/atomic_file.h"
#include "lq/formats/output_guard.h"
#include "lq/util/errors.h"

namespace lq::cli {

CurrentFile::CurrentFile(ToolContext& ctx, const std::string& file)
    : ctx_(ctx), previous_(ctx.current_file), exceptions_(std::uncaught_exceptions()) {
  ctx_.current_file = file;
}

CurrentFile::~CurrentFile() {
  if (std::uncaught_exceptions() == exceptions_) ctx_.current_file = previous_;
}

std::string exit_status_help() {
  return "Exit status: 0 success; 1 the stage failed; 2 usage error; 3 bad input (unreadable, invalid, "
         "wrong schema, bad parameter value); 4 cannot write output. Outputs are written atomically: on any "
         "failure no output file is left behind.";
}

ToolContext::ToolContext(std::string tool, std::vector<std::string> argv)
    : tool_(std::move(tool)), argv_(std::move(argv)) {}

void ToolContext::info(const std::string& message) const {
  if (!quiet) std::cerr << tool_ << ": " << message << "\n";
}

void ToolContext::warn(const std::string& message) {
  warnings_.push_back(message);
  if (!quiet) std::cerr << tool_ << ": warning: " << message << "\n";
}

void ToolContext::warn_result(const std::string& message) {
  warnings_.push_back(message);
  std::cerr << tool_ << ": warning: " << message << "\n";
}

WarningSink ToolContext::warning_sink() {
  return [this](const std::string& m) { warn(m); };
}

Progress ToolContext::progress() {
  if (quiet) return no_progress();
  const bool tty = isatty(STDERR_FILENO);
  return [this, tty](double fraction, const std::string& phase) {
    const int percent = int(fraction * 100);
    if (tty) {
      if (phase != last_phase_ || percent != last_percent_)
        std::cerr << "\r" << tool_ << ": " << phase << " " << percent << "%\033[K" << (fraction >= 1 ? "\n" : "")
                  << std::flush;
    } else if (phase != last_phase_) {
      std::cerr << tool_ << ": " << phase << "\n";
    }
    last_phase_ = phase;
    last_percent_ = percent;
    return true;
  };
}

namespace {
CLI::Validator number_at_least(double low, bool strict, const std::string& name) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(strict ? v > low : v >= low))
          return std::string("must be ") + (strict ? "> " : ">= ") + (low == 0 ? "0" : std::to_string(low)) + ", got '" + text + "'";
        return "";
      },
      name);
}
}  // namespace

CLI::Validator non_negative() { return number_at_least(0, false, "NONNEGATIVE"); }
CLI::Validator positive() { return number_at_least(0, true, "POSITIVE"); }

void check_finite_numbers(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_type_name().rfind("FLOAT", 0) != 0) continue;
    for (const std::string& text : opt->results()) {
      const double v = std::strtod(text.c_str(), nullptr);
      if (!std::isfinite(v))
        throw CLI::ValidationError(opt->get_name(), "'" + text + "' is not a finite number");
    }
  }
}

void add_common_flags(CLI::App& app, ToolContext& ctx) {
  app.add_flag("-q,--quiet", ctx.quiet, "Print errors only: no progress, no warnings (they still go to the sidecar)");
  app.add_flag("-v,--verbose", ctx.verbose, "More detail on stderr (timings, figures); repeat for debug output");
  app.set_version_flag("--version", std::string(LQ_VERSION) + " (git " + LQ_GIT + ")");
  app.footer(exit_status_help());
}

int run_tool(CLI::App& app, int argc, char** argv, ToolContext& ctx, const std::function<void()>& body) {
  formats::install_interrupt_cleanup();
  formats::guard_run_files();
  try {
    app.parse(argc, argv);
    check_finite_numbers(app);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e, std::cout, std::cerr);
      return kSuccess;
    }
    std::cerr << ctx.tool() << ": error: " << e.what() << " (see --help)\n";
    return kUsage;
  }
  auto prefix = [&](const std::string& file) { return ctx.tool() + ": error: " + (file.empty() ? "" : file + ": "); };
  try {
    body();
    return kSuccess;
  } catch (const formats::SameFileError& e) {
    std::cerr << prefix("") << e.what() << "\n";
    return kUsage;
  } catch (const IoError& e) {
    std::cerr << prefix(e.path()) << e.what() << "\n";
    return e.kind() == IoError::Kind::Write ? kCannotWrite : kBadInput;
  } catch (const InputError& e) {
    std::cerr << prefix(ctx.current_file) << e.what() << "\n";
    return kBadInput;
  } catch (const SolverError& e) {
    std::cerr << prefix(ctx.current_file) << "stage failed: " << e.what() << "\n";
    return kStageFailed;
  } catch (const Cancelled&) {
    std::cerr << prefix("") << "cancelled\n";
    return kStageFailed;
  } catch (const nlohmann::json::exception& e) {
    // Sidecars are validated where they are read; this names any value a reader still found of
    // the wrong type, as bad input rather than an internal error.
    std::cerr << prefix(ctx.current_file) << "malformed sidecar value: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << prefix(ctx.current_file) << "out of memory\n";
    return kStageFailed;
  } catch (const std::exception& e) {
    std::cerr << prefix(ctx.current_file) << "internal error: " << e.what() << "\n";
    return kStageFailed;
  }
}

}  // namespace lq::cli
