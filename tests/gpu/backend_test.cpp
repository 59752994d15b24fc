// The Vulkan backend's own pieces: memory type choice, device choice, validation counting.
#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/embedded_shaders.hpp"
#include "gpu/memory.hpp"
#include "support/gpu_fixture.hpp"

#include <cstring>
#include <gtest/gtest.h>

namespace motorka::test {
namespace {

TEST(MemoryType, RequiredFlagsFirstThenPreferred) {
  VkPhysicalDeviceMemoryProperties props{};
  props.memoryTypeCount = 3;
  props.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  props.memoryTypes[1].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  props.memoryTypes[2].propertyFlags =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  using gpu::chooseMemoryType;
  EXPECT_EQ(chooseMemoryType(props, 0b111, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, 0), 1u);
  EXPECT_EQ(chooseMemoryType(props, 0b111, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT), 2u);
  EXPECT_EQ(chooseMemoryType(props, 0b011, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT), 1u);
  EXPECT_EQ(chooseMemoryType(props, 0b111, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 0u);
  EXPECT_EQ(chooseMemoryType(props, 0b110, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 1u);
  EXPECT_FALSE(chooseMemoryType(props, 0b001, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, 0));
}

TEST(EmbeddedShaders, EveryModuleIsSpirv) {
  ASSERT_FALSE(shaders::all().empty());
  for (const shaders::Module* m : shaders::all()) {
    ASSERT_GE(m->words.size(), 5u) << m->name;
    EXPECT_EQ(m->words[0], 0x07230203u) << m->name;
  }
  EXPECT_NO_THROW(shaders::find("per_pixel.frag"));
  EXPECT_THROW(shaders::find("nonexistent.frag"), std::runtime_error);
}

TEST(DeviceChoice, ForcedByNameAndRefusedWhenAbsent) {
  gpu::ContextOptions options;
  options.device = "LLVMPIPE";  // case-insensitive
  gpu::Context ctx(options);
  EXPECT_NE(ctx.deviceName().find("llvmpipe"), std::string::npos);
  EXPECT_NE(ctx.driverDescription().find("Mesa"), std::string::npos);

  options.device = "no-such-gpu";
  try {
    gpu::Context missing(options);
    FAIL() << "a device that does not exist was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-gpu"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("llvmpipe"), std::string::npos) << "lists the devices found";
  }
}

TEST(Validation, MessagesAreCounted) {
  // A deliberately invalid call: a buffer of size 0 (VUID-VkBufferCreateInfo-size-00912). If this
  // were not counted, "zero validation messages" everywhere else would prove nothing.
  gpu::ContextOptions options;
  options.validation = true;
  options.device = "llvmpipe";
  options.echoMessages = false;
  gpu::Context ctx(options);
  EXPECT_EQ(ctx.validationMessageCount(), 0u);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  vkCreateBuffer(ctx.device(), &info, nullptr, &buffer);
  if (buffer) vkDestroyBuffer(ctx.device(), buffer, nullptr);
  EXPECT_GE(ctx.validationMessageCount(), 1u);
  ASSERT_FALSE(ctx.validationMessages().empty());
  EXPECT_NE(ctx.validationMessages()[0].find("00912"), std::string::npos) << ctx.validationMessages()[0];
}

class Upload : public GpuTest {};

TEST_F(Upload, StagedBufferRoundTrips) {
  // Device-local buffer filled through staging, copied back to a host buffer.
  std::vector<uint32_t> data(1000);
  for (uint32_t i = 0; i < data.size(); ++i) data[i] = i * 2654435761u;
  gpu::Context& ctx = context();
  gpu::Buffer device = gpu::uploadBuffer(ctx, data.data(), data.size() * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "test");
  gpu::Buffer host = gpu::createHostBuffer(ctx, data.size() * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "back", true);
  ctx.submitAndWait("the test's copy", [&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, 0, data.size() * 4};
    vkCmdCopyBuffer(cmd, device.get(), host.get(), 1, &copy);
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_HOST_READ_BIT);
  });
  gpu::invalidate(ctx, host);
  EXPECT_EQ(std::memcmp(host.mapped, data.data(), data.size() * 4), 0);
}

}  // namespace
}  // namespace motorka::test
