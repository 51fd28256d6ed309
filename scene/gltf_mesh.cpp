#include "scene/gltf_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "base/error.h"
#include "image/image_data.h"

namespace btfx::scene {
namespace {

// Images are not decoded here: a base-colour texture is read from its file by scene/mesh_assets.cpp.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

struct Reader {
  const tinygltf::Model& model;
  std::string file;
  engine::Mesh mesh;
  bool missingNormals = false;
  bool missingTexcoords = false; // some primitive has no TEXCOORD_0

  [[noreturn]] void fail(const std::string& where, const std::string& message) const {
    throw Failure(inputError(file, where, message));
  }

  // The bytes of `count` elements of accessor a, each `size` bytes, checked against its buffer.
  struct View {
    const unsigned char* first;
    size_t stride;
  };
  View view(int index, int type, int componentType, size_t size, const std::string& where) const {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail(where, "no such accessor " + std::to_string(index));
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.type != type || a.componentType != componentType) fail(where, "accessor " + std::to_string(index) + " of an unexpected type");
    if (a.sparse.isSparse) fail(where, "sparse accessors are not read");
    if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size()) fail(where, "accessor without a buffer view");
    const tinygltf::BufferView& bv = model.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size()) fail(where, "buffer view without a buffer");
    const std::vector<unsigned char>& data = model.buffers[size_t(bv.buffer)].data;
    const size_t stride = bv.byteStride ? bv.byteStride : size;
    if (stride < size) fail(where, "a byte stride smaller than its element");
    const uint64_t start = uint64_t(bv.byteOffset) + a.byteOffset;
    const uint64_t end = a.count == 0 ? start : start + uint64_t(a.count - 1) * stride + size;
    if (a.byteOffset + (a.count == 0 ? 0 : uint64_t(a.count - 1) * stride + size) > bv.byteLength || end > data.size())
      fail(where, "accessor " + std::to_string(index) + " runs past its buffer");
    return {data.data() + start, stride};
  }

  // A float attribute of one vertex each beside POSITION's `count`, or none if the primitive lacks it.
  std::optional<View> attribute(const tinygltf::Primitive& p, const std::string& name, int type, size_t size, size_t count,
                                const std::string& where) const {
    const auto found = p.attributes.find(name);
    if (found == p.attributes.end()) return std::nullopt;
    const View v = view(found->second, type, TINYGLTF_COMPONENT_TYPE_FLOAT, size, where + "." + name);
    if (model.accessors[size_t(found->second)].count != count) fail(where, name + " and POSITION counts differ");
    return v;
  }

  void primitive(const tinygltf::Primitive& p, const glm::dmat4& transform, const std::string& where) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) return; // points and lines are not drawn
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) fail(where, "no POSITION attribute");
    const View positions = view(position->second, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, 12, where + ".POSITION");
    const size_t count = model.accessors[size_t(position->second)].count;
    const std::optional<View> normals = attribute(p, "NORMAL", TINYGLTF_TYPE_VEC3, 12, count, where);
    const std::optional<View> texcoords = attribute(p, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, 8, count, where);
    missingNormals |= !normals;
    missingTexcoords |= !texcoords;
    const uint32_t base = uint32_t(mesh.vertexCount());
    if (uint64_t(base) + count > (1u << 26)) fail(where, "more than 64 Mi vertices");
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
    for (size_t v = 0; v < count; ++v) {
      float p3[3], n3[3] = {0, 0, 0};
      std::memcpy(p3, positions.first + v * positions.stride, 12);
      if (normals) std::memcpy(n3, normals->first + v * normals->stride, 12);
      const glm::dvec3 q(transform * glm::dvec4(p3[0], p3[1], p3[2], 1.0));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) fail(where, "a position that is not finite");
      glm::dvec3 n = normalMatrix * glm::dvec3(n3[0], n3[1], n3[2]);
      if (glm::length(n) > 0 && std::isfinite(glm::length(n))) n = glm::normalize(n);
      else n = glm::dvec3(0.0);
      mesh.positions.insert(mesh.positions.end(), {float(q.x), float(q.y), float(q.z)});
      mesh.normals.insert(mesh.normals.end(), {float(n.x), float(n.y), float(n.z)});
      float uv[2] = {0, 0};
      if (texcoords) std::memcpy(uv, texcoords->first + v * texcoords->stride, 8);
      if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) fail(where, "a texture coordinate that is not finite");
      mesh.texcoords.insert(mesh.texcoords.end(), {uv[0], uv[1]});
    }
    std::vector<uint32_t> indices;
    if (p.indices < 0) {
      for (uint32_t v = 0; v < count; ++v) indices.push_back(v);
    } else {
      if (size_t(p.indices) >= model.accessors.size()) fail(where, "no such index accessor");
      const tinygltf::Accessor& a = model.accessors[size_t(p.indices)];
      const size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1
                          : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 4;
      if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && size == 4) fail(where + ".indices", "indices of an unexpected type");
      const View iv = view(p.indices, TINYGLTF_TYPE_SCALAR, a.componentType, size, where + ".indices");
      for (size_t i = 0; i < a.count; ++i) {
        uint32_t x = 0;
        std::memcpy(&x, iv.first + i * iv.stride, size); // little-endian, as glTF is
        if (x >= count) fail(where + ".indices", "index " + std::to_string(x) + " beyond the " + std::to_string(count) + " vertices");
        indices.push_back(x);
      }
    }
    if (indices.size() % 3 != 0) fail(where, "a triangle list whose length is not a multiple of 3");
    for (uint32_t i : indices) mesh.indices.push_back(base + i);
  }

  void node(int index, const glm::dmat4& parent, int depth) {
    if (index < 0 || size_t(index) >= model.nodes.size()) fail("nodes", "no such node " + std::to_string(index));
    if (depth > 64) fail("nodes", "nodes nested deeper than 64 (a cycle?)");
    const tinygltf::Node& n = model.nodes[size_t(index)];
    glm::dmat4 local(1.0);
    if (n.matrix.size() == 16) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) local[c][r] = n.matrix[size_t(c * 4 + r)]; // column-major, as glm
    } else {
      if (n.translation.size() == 3) local = glm::translate(local, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
      if (n.rotation.size() == 4) local *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
      if (n.scale.size() == 3) local = glm::scale(local, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    const glm::dmat4 transform = parent * local;
    if (n.mesh >= 0) {
      if (size_t(n.mesh) >= model.meshes.size()) fail("nodes[" + std::to_string(index) + "]", "no such mesh");
      const tinygltf::Mesh& m = model.meshes[size_t(n.mesh)];
      for (size_t p = 0; p < m.primitives.size(); ++p)
        primitive(m.primitives[p], transform, "meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]");
    }
    for (int child : n.children) node(child, transform, depth + 1);
  }
};

// The file of a base-colour texture: an image the glTF names by a relative URI (embedded images, in a
// buffer view or a data URI, are not read: an Input error says so).
std::filesystem::path textureFile(const tinygltf::Model& model, const tinygltf::TextureInfo& info, const std::filesystem::path& gltf,
                                  const std::string& where) {
  const std::string file = gltf.string(), at = where + ".baseColorTexture";
  if (info.texCoord != 0) throw Failure(inputError(file, at, "only TEXCOORD_0 is read"));
  if (size_t(info.index) >= model.textures.size()) throw Failure(inputError(file, at, "no such texture " + std::to_string(info.index)));
  const int source = model.textures[size_t(info.index)].source;
  if (source < 0 || size_t(source) >= model.images.size()) throw Failure(inputError(file, at, "a texture without an image"));
  const tinygltf::Image& image = model.images[size_t(source)];
  if (image.bufferView >= 0 || image.uri.empty() || image.uri.rfind("data:", 0) == 0)
    throw Failure(inputError(file, "images[" + std::to_string(source) + "]", "embedded images are not read: give the texture as a PNG file"));
  const std::filesystem::path texture = gltf.parent_path() / image.uri;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(texture, ec))
    throw Failure(inputError(file, "images[" + std::to_string(source) + "].uri", "no such file: " + texture.string()));
  return texture;
}

} // namespace

bool isGltfFile(const std::filesystem::path& path) {
  const std::string extension = image::lowerExtension(path);
  return extension == ".gltf" || extension == ".glb";
}

GltfMesh readGltfMesh(const std::filesystem::path& path) {
  const std::string file = path.string();
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = image::lowerExtension(path) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file) : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  if (!ok) throw Failure(inputError(file, "", "not a glTF 2.0 file tinygltf can read: " + (err.empty() ? std::string("unknown error") : err)));
  Reader r{model, file, {}, false};
  std::vector<int> roots;
  if (model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size()) roots = model.scenes[size_t(model.defaultScene)].nodes;
  else if (!model.scenes.empty()) roots = model.scenes[0].nodes;
  else
    for (size_t i = 0; i < model.nodes.size(); ++i) roots.push_back(int(i));
  for (int n : roots) r.node(n, glm::dmat4(1.0), 0);
  if (r.mesh.indices.empty()) throw Failure(inputError(file, "meshes", "no triangles in the default scene"));
  if (r.missingNormals) engine::addShadingNormals(r.mesh);
  if (r.missingTexcoords) r.mesh.texcoords.clear(); // texture coordinates for all of the mesh or none
  GltfMesh out{std::move(r.mesh), std::nullopt};
  for (const tinygltf::Mesh& m : model.meshes)
    for (const tinygltf::Primitive& p : m.primitives)
      if (!out.material && p.material >= 0 && size_t(p.material) < model.materials.size()) {
        const std::string where = "materials[" + std::to_string(p.material) + "].pbrMetallicRoughness";
        const tinygltf::PbrMetallicRoughness& pbr = model.materials[size_t(p.material)].pbrMetallicRoughness;
        MaterialDesc material;
        if (pbr.baseColorTexture.index >= 0) material.baseColorTexture = textureFile(model, pbr.baseColorTexture, path, where);
        if (pbr.baseColorFactor.size() >= 3)
          material.baseColor = glm::clamp(glm::dvec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.0, 1.0);
        material.roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
        material.metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
        out.material = material;
      }
  return out;
}

} // namespace btfx::scene
