# pipeline/results: post-processing of pipeline runs (envelopes, cycles, strain checks) on the
# analysis' named results; it uses the pipeline module and nothing above it.
aspi_module(NAME pipeline_results PUBLIC_DEPS aspi::pipeline nlohmann_json::nlohmann_json
  DEPS aspi::guidelines)
