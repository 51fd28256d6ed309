#include "capture/objects/object.h"
#include "base/error.h"

namespace btfx::capture {

std::vector<std::string> builtinObjectNames() { return {"postbox", "can", "bear"}; }

Object makeBuiltinObject(const std::string& name, int triangles) {
  if (triangles < kMinTriangles || triangles > kMaxTriangles)
    throw Failure(inputError({}, "--triangles", "expected " + std::to_string(kMinTriangles) + " to " +
                                                    std::to_string(kMaxTriangles) + ", got " + std::to_string(triangles)));
  if (name == "postbox") return makePostBox(triangles);
  if (name == "can") return makeCan(triangles);
  if (name == "bear") return makeBear(triangles);
  throw Failure(inputError({}, "OBJECT", "unknown object \"" + name + "\" (expected postbox, can or bear)"));
}

} // namespace btfx::capture
