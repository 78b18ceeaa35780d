# report: what runs write and show: output writers (summary.json, history.csv, profiles, VTU),
# HTML reports with SVG plots, the calibration report, the validation table and document with
# their guideline baselines, the input reference. Everything but the app may be used here.
aspi_module(NAME report PUBLIC_DEPS aspi::core aspi::io aspi::soil aspi::interface
  aspi::guidelines aspi::drivers aspi::pipeline aspi::pipeline_results aspi::cases
  aspi::calibration aspi::uq nlohmann_json::nlohmann_json)
target_compile_definitions(aspi_report PRIVATE ASPI_VERSION="${PROJECT_VERSION}")
