// The `aspi` command line: subcommands run, report, validate, calibrate, bench, keys and uq,
// --help, exit codes 0/1/2.
#include "app/cli.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/bench_command.hpp"
#include "app/calibrate_command.hpp"
#include "app/keys_command.hpp"
#include "app/report_command.hpp"
#include "app/run_command.hpp"
#include "app/uq_command.hpp"
#include "app/validate_command.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/input_file.hpp"

namespace aspi::app {

int run_cli(int argc, char** argv) {
  CLI::App app(
      "aspi " ASPI_VERSION
      ": axial soil-pipe interaction, a hybrid Winkler-interface simulator for buried pipelines");
  app.set_version_flag("--version", "aspi " ASPI_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  aspi run cases/thesis/pullout_rough_34.yaml --out runs/pullout_rough_34 --report\n"
      "  aspi report runs/pullout_rough_34\n"
      "  aspi validate --json runs/validation.json\n"
      "  aspi calibrate cases/calibration/fujian_sand_rough.yaml --out runs/calibration_rough\n"
      "  aspi bench pipeline --length-km 10 --element-m 0.5 --cycles 50\n"
      "  aspi keys pipeline\n"
      "  aspi uq cases/uq/landslide_1km_rough_interface.yaml --out runs/uq_landslide\n\n"
      "Exit codes: 0 success, 1 the computation failed, 2 bad input.\n"
      "Run `aspi <subcommand> --help` for the options of each.");
  RunOptions run_options;
  ValidateOptions validate_options;
  ReportOptions report_options;
  CLI::App* run = add_run_command(app, run_options);
  CLI::App* report = add_report_command(app, report_options);
  CLI::App* validate = add_validate_command(app, validate_options);
  CalibrateOptions calibrate_options;
  CLI::App* calibrate = add_calibrate_command(app, calibrate_options);
  BenchOptions bench_options;
  CLI::App* bench_pipeline = add_bench_command(app, bench_options);
  KeysOptions keys_options;
  CLI::App* keys = add_keys_command(app, keys_options);
  UqOptions uq_options;
  CLI::App* uq = add_uq_command(app, uq_options);
  // Every command that reads input files takes the same bound on their size.
  double max_input_mb = static_cast<double>(io::kDefaultInputSizeLimit) / (1u << 20);
  for (CLI::App* reader : {run, validate, calibrate, uq})
    reader
        ->add_option("--max-input-mb", max_input_mb,
                     "Largest input file (case, model, spec, history table) read, in MB "
                     "(default 4)")
        ->check(CLI::Range(0.001, 1e6));
  // An empty path (an unset shell variable) is a usage error wherever a path is asked for.
  const CLI::Validator non_empty(
      [](std::string& value) {
        return value.empty() ? std::string("is empty (an unset shell variable?)") : std::string();
      },
      "", "non-empty");
  for (CLI::App* command : {run, report, calibrate, uq})
    command->get_option("--out")->check(non_empty);
  validate->get_option("--json")->check(non_empty);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; anything else is a usage error.
    const int printed = app.exit(e);
    return printed == 0 ? core::kExitOk : core::kExitInput;
  }
  io::set_input_size_limit(static_cast<std::uintmax_t>(max_input_mb * (1u << 20)));
  try {
    if (run->parsed()) return run_command(run_options);
    if (validate->parsed()) return validate_command(validate_options);
    if (report->parsed()) return report_command(report_options);
    if (calibrate->parsed()) return calibrate_command(calibrate_options);
    if (bench_pipeline->parsed()) return bench_pipeline_command(bench_options);
    if (keys->parsed()) return keys_command(keys_options);
    if (uq->parsed()) return uq_command(uq_options);
  } catch (...) {
    // The commands map their own errors; this is the last guard against a crash.
    return core::report_failure(std::current_exception(), core::Phase::computation);
  }
  return core::kExitInput;
}

}  // namespace aspi::app
