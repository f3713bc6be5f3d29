#include "engine/scene/materials.h"

#include <cstdlib>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace engine {
namespace {

// Sets (or with nullptr unsets) an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(scene_materials, ShippedPresetsHaveTheDocumentedValues) {
  const MaterialsLoad load = loadMaterials("assets/materials.yaml");
  ASSERT_TRUE(load.errors.empty()) << load.errors.front().str();
  ASSERT_TRUE(load.library);
  const Material* v = load.library->find("vicryl-3-0");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->name, "vicryl-3-0");
  EXPECT_DOUBLE_EQ(v->diameter, 0.25e-3);
  EXPECT_DOUBLE_EQ(v->collisionDiameter, 0.25e-3);
  EXPECT_DOUBLE_EQ(v->youngModulus, 7.0e9);
  EXPECT_DOUBLE_EQ(v->poissonRatio, 0.35);
  EXPECT_DOUBLE_EQ(v->density, 1530);
  EXPECT_DOUBLE_EQ(v->ruptureForce, 17.4);
  const Material* p = load.library->find("paper-vicryl-3-0");
  ASSERT_NE(p, nullptr);
  EXPECT_DOUBLE_EQ(p->diameter, 1.5e-3);
  EXPECT_DOUBLE_EQ(p->collisionDiameter, 0.4e-3);
  EXPECT_DOUBLE_EQ(p->youngModulus, 3.0e9);
  EXPECT_DOUBLE_EQ(p->poissonRatio, 0.35);
  EXPECT_DOUBLE_EQ(p->density, 1530);
  EXPECT_DOUBLE_EQ(p->ruptureForce, 17.4);
  EXPECT_EQ(load.library->find("catgut"), nullptr);
}

TEST(scene_materials, MissingFileIsAnErrorWithoutPosition) {
  const MaterialsLoad load = loadMaterials("no/such/materials.yaml");
  EXPECT_FALSE(load.library);
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].file, "no/such/materials.yaml");
  EXPECT_EQ(load.errors[0].line, 0);
  EXPECT_FALSE(load.errors[0].message.empty());
}

TEST(scene_materials, FoundByWalkingUpFromTheScene) {
  const ScopedEnv env("SUTURESIM_ASSETS", nullptr);
  EXPECT_EQ(findMaterialsFile("assets/scenes/cantilever.yaml"), "assets/materials.yaml");
  EXPECT_EQ(findMaterialsFile("tests/engine/scene/bad/unknown_key.yaml"), "assets/materials.yaml");
}

TEST(scene_materials, EnvironmentVariableOverridesTheSearch) {
  const ScopedEnv env("SUTURESIM_ASSETS", "/opt/suturesim-assets");
  EXPECT_EQ(findMaterialsFile("assets/scenes/cantilever.yaml"), "/opt/suturesim-assets/materials.yaml");
}

}  // namespace
}  // namespace engine
