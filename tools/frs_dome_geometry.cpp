// Writes the FRS dome and eyelet meshes (OBJ) of a geometry file:
//   frs_dome_geometry GEOMETRY.yaml [OUT_DIR]      (OUT_DIR: the geometry file's directory)
// The committed assets/meshes/frs-dome/*.obj come from this; tests/exercises checks them.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "exercises/frs_dome_knot/dome_files.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: frs_dome_geometry GEOMETRY.yaml [OUT_DIR]\n";
    return 2;
  }
  const std::filesystem::path geometryFile = argv[1];
  const exercises::DomeGeometryLoad load = exercises::loadDomeGeometry(geometryFile.string());
  if (!load.geometry) {
    for (const engine::ConfigError& e : load.errors) std::cerr << e.str() << "\n";
    return 2;
  }
  const std::filesystem::path dir = argc == 3 ? std::filesystem::path(argv[2]) : geometryFile.parent_path();
  for (const auto& [name, text] : exercises::domeMeshFiles(*load.geometry, geometryFile.filename().string())) {
    const std::filesystem::path out = dir / name;
    std::ofstream f(out, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) {
      std::cerr << "frs_dome_geometry: cannot write " << out.string() << "\n";
      return 1;
    }
    std::cout << out.string() << "\n";
  }
  return 0;
}
