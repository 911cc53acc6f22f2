// The on-disk cache of compiled models: a model read back from it is the one MuJoCo's XML
// compiler gives, buffer for buffer, and a run from the cache steps exactly as the compiled one.
#include "sim/compiled_model_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace testbed::sim {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("testbed_model_cache_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

ModelPtr compile(const fs::path& mjcf) {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(mjcf.c_str(), nullptr, error, sizeof error));
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(CompiledModelCache, AModelReadBackIsTheCompiledOneBitForBit) {
  for (const char* cell : {"ur5_draw", "irb120_fingerprint"}) {
    const fs::path mjcf = fs::path(TESTBED_MODELS_DIR) / (std::string(cell) + ".xml");
    const std::string text = read_text(mjcf);
    const CompiledModelCache cache(fresh_dir(cell));
    EXPECT_EQ(cache.load(text), nullptr) << "an empty cache has nothing";
    const ModelPtr compiled = compile(mjcf);
    cache.store(text, *compiled);
    ASSERT_TRUE(fs::exists(cache.file_for(text))) << cell;
    const ModelPtr cached = cache.load(text);
    ASSERT_NE(cached, nullptr) << cell;
    ASSERT_EQ(cached->nbuffer, compiled->nbuffer);
    EXPECT_EQ(std::memcmp(cached->buffer, compiled->buffer, compiled->nbuffer), 0) << cell;
    EXPECT_EQ(std::memcmp(&cached->opt, &compiled->opt, sizeof(mjOption)), 0) << cell;
    // And they step alike: 200 steps from the home keyframe, qpos bit for bit.
    World a(ModelPtr(mj_copyModel(nullptr, compiled.get())));
    World b(ModelPtr(mj_copyModel(nullptr, cached.get())));
    a.reset_to_keyframe("home");
    b.reset_to_keyframe("home");
    for (int i = 0; i < 200; ++i) {
      a.step();
      b.step();
    }
    EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * compiled->nq), 0);
    fs::remove_all(cache.file_for(text).parent_path());
  }
}

TEST(CompiledModelCache, OtherTextOtherKeyAndACorruptFileIsAMiss) {
  const fs::path mjcf = fs::path(TESTBED_MODELS_DIR) / "ur5_draw.xml";
  const std::string text = read_text(mjcf);
  const CompiledModelCache cache(fresh_dir("corrupt"));
  EXPECT_NE(cache.file_for(text), cache.file_for(text + " "));
  cache.store(text, *compile(mjcf));
  EXPECT_EQ(cache.load(text + "<!-- edited -->"), nullptr);
  {
    std::ofstream out(cache.file_for(text), std::ios::binary | std::ios::trunc);
    out << "not a model";
  }
  EXPECT_EQ(cache.load(text), nullptr);
  fs::remove_all(cache.file_for(text).parent_path());
}

TEST(CompiledModelCache, OffOrAnUnwritableFolderIsNoCache) {
  EXPECT_FALSE(CompiledModelCache(std::nullopt).enabled());
  const CompiledModelCache unwritable(fs::path("/proc/testbed_cannot_write_here"));
  const fs::path mjcf = fs::path(TESTBED_MODELS_DIR) / "ur5_draw.xml";
  const std::string text = read_text(mjcf);
  unwritable.store(text, *compile(mjcf));  // no throw
  EXPECT_EQ(unwritable.load(text), nullptr);
}

}  // namespace
}  // namespace testbed::sim

namespace testbed::sim {
namespace {

// A model whose assets come from files is compiled on every load: its text alone does not say
// what it is, so a cached copy would keep an edited asset's old content.
TEST(LoadModel, AModelWithFileAssetsSeesAnEditedAsset) {
  const fs::path dir = fresh_dir("file_assets");
  fs::create_directories(dir);
  const auto write_hfield = [&](float a, float b) {
    // MuJoCo's binary height field: int32 rows, int32 columns, then float32 heights row by row.
    std::ofstream out(dir / "h.bin", std::ios::binary | std::ios::trunc);
    const std::int32_t rows = 1, cols = 2;
    const float h[2] = {a, b};
    out.write(reinterpret_cast<const char*>(&rows), sizeof rows);
    out.write(reinterpret_cast<const char*>(&cols), sizeof cols);
    out.write(reinterpret_cast<const char*>(h), sizeof h);
  };
  {
    std::ofstream xml(dir / "m.xml");
    xml << R"(<mujoco><asset><hfield name="h" file="h.bin" size="1 1 0.1 0.01"/></asset>
      <worldbody><geom type="hfield" hfield="h"/></worldbody></mujoco>)";
  }
  write_hfield(0.0f, 1.0f);
  const ModelPtr first = load_model(dir / "m.xml");
  write_hfield(1.0f, 0.0f);
  const ModelPtr second = load_model(dir / "m.xml");
  // MuJoCo scales the heights to [0, 1]: the edit swaps them.
  EXPECT_FLOAT_EQ(first->hfield_data[0], 0.0f);
  EXPECT_FLOAT_EQ(second->hfield_data[0], 1.0f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::sim
