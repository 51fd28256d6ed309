#include "engine/vk/shader.h"

#include <cstdlib>
#include <fstream>
#include <unordered_map>

#include "base/error.h"
#include "engine/vk/device.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {
namespace {

// SPIR-V opcodes and enums used below (SPIR-V 1.6 specification, section 3).
enum : uint32_t {
  kOpEntryPoint = 15, kOpExecutionMode = 16, kOpTypeImage = 25, kOpTypeSampler = 26, kOpTypeSampledImage = 27,
  kOpTypeStruct = 30, kOpTypePointer = 32, kOpConstant = 43, kOpVariable = 59, kOpDecorate = 71,
  kOpExecutionModeId = 331,
};
enum : uint32_t { kDecorationBlock = 2, kDecorationBufferBlock = 3, kDecorationBinding = 33, kDecorationDescriptorSet = 34 };
enum : uint32_t { kStorageUniformConstant = 0, kStorageUniform = 2, kStoragePushConstant = 9, kStorageStorageBuffer = 12 };
enum : uint32_t { kModeLocalSize = 17, kModeLocalSizeId = 38 };
enum : uint32_t { kDimBuffer = 5 };

struct Id {
  uint32_t opcode = 0;
  uint32_t typeId = 0;      // pointee for pointers, type for variables
  uint32_t storageClass = ~0u;
  uint32_t binding = ~0u, set = ~0u;
  uint32_t value = 0;       // OpConstant
  uint32_t sampled = 0;     // OpTypeImage: 1 sampled, 2 storage
  uint32_t dim = ~0u;       // OpTypeImage: its Dim (5: Buffer, a texel buffer)
  bool bufferBlock = false;
};

[[noreturn]] void malformed(const std::string& name, const std::string& what) {
  throw Failure(runtimeError("shader " + name + ": " + what));
}

VkShaderStageFlagBits stageOf(uint32_t model) {
  switch (model) {
  case 0: return VK_SHADER_STAGE_VERTEX_BIT;
  case 4: return VK_SHADER_STAGE_FRAGMENT_BIT;
  case 5: return VK_SHADER_STAGE_COMPUTE_BIT;
  default: return VK_SHADER_STAGE_ALL;
  }
}

} // namespace

ShaderInterface reflectSpirv(const std::vector<uint32_t>& words, const std::string& name) {
  if (words.size() < 5 || words[0] != 0x07230203) malformed(name, "not a SPIR-V module");
  const uint32_t bound = words[3];
  // Compilers write the largest id + 1, and each id is defined by an instruction of two words at least:
  // a bound beyond the module's length is corrupt, and would size the table below from a few input bytes.
  if (bound > (1u << 22) || bound > words.size()) malformed(name, "id bound too large");
  std::vector<Id> ids(bound);
  ShaderInterface out;
  uint32_t localSizeIds[3] = {0, 0, 0};
  bool haveLocalSizeId = false;

  for (size_t at = 5; at < words.size();) {
    const uint32_t opcode = words[at] & 0xffff, count = words[at] >> 16;
    if (count == 0 || at + count > words.size()) malformed(name, "truncated instruction");
    const uint32_t* w = &words[at];
    auto id = [&](uint32_t i) -> Id& {
      if (i >= count) malformed(name, "instruction too short for its operands");
      if (w[i] >= bound) malformed(name, "id out of range");
      return ids[w[i]];
    };
    switch (opcode) {
    case kOpEntryPoint:
      if (count < 2) malformed(name, "instruction too short for its operands");
      out.stage = stageOf(w[1]);
      break;
    case kOpExecutionMode:
    case kOpExecutionModeId:
      if (count >= 6 && w[2] == kModeLocalSize) out.localSize = {w[3], w[4], w[5]};
      if (count >= 6 && w[2] == kModeLocalSizeId) {
        haveLocalSizeId = true;
        localSizeIds[0] = w[3], localSizeIds[1] = w[4], localSizeIds[2] = w[5];
      }
      break;
    case kOpDecorate:
      if (count >= 3 && w[2] == kDecorationBufferBlock) id(1).bufferBlock = true;
      if (count >= 4 && w[2] == kDecorationBinding) id(1).binding = w[3];
      if (count >= 4 && w[2] == kDecorationDescriptorSet) id(1).set = w[3];
      break;
    case kOpTypeStruct:
    case kOpTypeSampler: id(1).opcode = opcode; break;
    case kOpTypeSampledImage:
      if (count >= 3) id(1).opcode = opcode, id(1).typeId = w[2];
      break;
    case kOpTypeImage:
      if (count >= 9) id(1).opcode = opcode, id(1).dim = w[3], id(1).sampled = w[7];
      break;
    case kOpTypePointer:
      if (count >= 4) id(1).opcode = opcode, id(1).storageClass = w[2], id(1).typeId = w[3];
      break;
    case kOpConstant:
      if (count >= 4) id(2).opcode = opcode, id(2).value = w[3];
      break;
    case kOpVariable:
      if (count >= 4) id(2).opcode = opcode, id(2).typeId = w[1], id(2).storageClass = w[3];
      break;
    default: break;
    }
    at += count;
  }
  if (haveLocalSizeId)
    for (int i = 0; i < 3; ++i) {
      if (localSizeIds[i] >= bound || ids[localSizeIds[i]].opcode != kOpConstant) malformed(name, "LocalSizeId not a constant");
      out.localSize[i] = ids[localSizeIds[i]].value;
    }

  for (const Id& var : ids) {
    if (var.opcode != kOpVariable) continue;
    if (var.storageClass == kStoragePushConstant) out.usesPushConstants = true;
    if (var.binding == ~0u) continue;
    if (var.set != 0) malformed(name, "uses descriptor set " + std::to_string(var.set) + "; btfx shaders use set 0 only");
    if (var.typeId >= bound) malformed(name, "variable type out of range");
    const Id& pointer = ids[var.typeId];
    if (pointer.typeId >= bound) malformed(name, "pointee out of range");
    const Id& type = ids[pointer.typeId];
    VkDescriptorType dt;
    if (var.storageClass == kStorageStorageBuffer || (var.storageClass == kStorageUniform && type.bufferBlock))
      dt = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    else if (var.storageClass == kStorageUniform)
      dt = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    else if (type.opcode == kOpTypeSampledImage) {
      if (type.typeId >= bound) malformed(name, "sampled image type out of range");
      dt = ids[type.typeId].dim == kDimBuffer ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    } else if (type.opcode == kOpTypeImage && type.dim == kDimBuffer)
      dt = type.sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    else if (type.opcode == kOpTypeImage)
      dt = type.sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
    else if (type.opcode == kOpTypeSampler)
      dt = VK_DESCRIPTOR_TYPE_SAMPLER;
    else
      malformed(name, "binding " + std::to_string(var.binding) + " has a descriptor type btfx does not use");
    out.bindings.push_back({var.binding, dt});
  }
  return out;
}

std::filesystem::path spirvDirectory() {
  if (const char* dir = std::getenv("BTFX_SPIRV_DIR"); dir && *dir) return dir;
  return BTFX_SPIRV_DIR;
}

Shader::Shader(const Device& device, const std::string& name) : device_(device.handle()), name_(name) {
  const std::filesystem::path path = spirvDirectory() / (name + ".spv");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Failure(Error{ErrorKind::Runtime, path.string(), {}, "compiled shader not found (build the btfx_spirv target, or set BTFX_SPIRV_DIR)"});
  const std::streamsize bytes = in.tellg();
  if (bytes <= 0 || bytes % 4) throw Failure(Error{ErrorKind::Runtime, path.string(), {}, "not a SPIR-V file"});
  std::vector<uint32_t> words(size_t(bytes) / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(words.data()), bytes);
  interface_ = reflectSpirv(words, name);

  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = size_t(bytes);
  info.pCode = words.data();
  VK_CHECK(vkCreateShaderModule(device_, &info, nullptr, &module_));
}

Shader::~Shader() { vkDestroyShaderModule(device_, module_, nullptr); }

} // namespace btfx::engine
