add_library(tilt_core world.cpp cell_text.cpp engine.cpp components.cpp direction.cpp model.cpp progress.cpp limits.cpp outcome.cpp outcome_json.cpp model_choice.cpp slip.cpp)
target_include_directories(tilt_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# nlohmann_json (header-only) for the shared JSON vocabulary (outcome_json.hpp).
target_link_libraries(tilt_core PUBLIC nlohmann_json::nlohmann_json)
