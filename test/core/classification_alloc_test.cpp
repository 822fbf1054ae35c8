// No heap allocation per frame after warm-up (issue 5): a counting global operator new, in its own binary.
#include "floor_features/core/classification.h"
#include "floor_features/core/simulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
std::atomic<long> g_allocations { 0 };
}

void* operator new(std::size_t size)
{
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size)
{
  return operator new(size);
}
void operator delete(void* p) noexcept
{
  std::free(p);
}
void operator delete[](void* p) noexcept
{
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}

namespace floor_features
{
namespace
{
SimulatedFrame frame(const char* scene_name, std::uint64_t index)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR "/test/scenes/") + scene_name, scene, &error))
      << error;
  SimulatedFrame f;
  renderFrame(scene, f, index);
  return f;
}

TEST(ClassifierAllocation, NoneAfterWarmUp)
{
  // Scenes with every stage busy: objects, cords, stairs (drop edges, regions), ramps.
  const SimulatedFrame frames[] = { frame("fig55_four_objects.yaml", 0), frame("fig56_stairs_top.yaml", 0),
                                    frame("fig59_ramp_up.yaml", 0), frame("cables_and_bumps.yaml", 1) };
  for (double resolution : { 0.02, 0.01 })
  {
    ClassifierParams params;
    params.grid.resolution_m = resolution;
    FloorClassifier classifier(params);
    classifier.classify(frames[0].depth.view(), frames[0].intrinsics, frames[0].base_from_camera);  // warm-up
    const long before = g_allocations.load();
    for (const SimulatedFrame& f : frames)
    {
      classifier.classify(f.depth.view(), f.intrinsics, f.base_from_camera);
      classifier.classify(f.cloud, f.base_from_camera);
    }
    classifier.unknownGrid();
    EXPECT_EQ(g_allocations.load() - before, 0) << resolution << " m cells";
  }
  // The counter counts: building a classifier allocates.
  const long before = g_allocations.load();
  FloorClassifier another;
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace floor_features
