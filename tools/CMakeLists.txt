# Generator of the committed scenes in scenes/.
add_executable(make_scenes make_scenes.cpp gltf_writer.cpp floor_plan.cpp)
target_link_libraries(make_scenes PRIVATE glm::glm nlohmann_json::nlohmann_json hollow_warnings)
target_include_directories(make_scenes PRIVATE ${PROJECT_SOURCE_DIR})

# Preetham's sky as an EXR environment map.
add_executable(bake_sky bake_sky.cpp)
target_link_libraries(bake_sky PRIVATE hollow_film hollow_warnings)
