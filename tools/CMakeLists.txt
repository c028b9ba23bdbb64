# The programs on top of the libraries: pictures/ (a library of the pictures)
# and cli/ (the morph executable). Both call the engine through its public
# headers only.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_subdirectory(pictures)
add_subdirectory(cli)
