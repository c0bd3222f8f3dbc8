# campaign: many runs described in one TOML file, split into resumable tasks
# for this machine or a Slurm job array, collected into one CSV (docs/campaign.md).
add_library(bouncekit_campaign
  src/spec.cpp
  src/results.cpp
  src/task.cpp
  src/collect.cpp
  src/slurm.cpp)
target_include_directories(bouncekit_campaign PUBLIC include)
target_link_libraries(bouncekit_campaign
  PUBLIC bouncekit_reduced bouncekit_cfd bouncekit_core nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
  PRIVATE bouncekit_warnings)
