// Textures as a WebGL host uploads them: RGBA, 8 bits a channel, one level, the filter and
// wrapping set with texParameteri, and no mipmaps, so the minifying filter must not ask for any
// (a GL_*_MIPMAP_* filter on a one-level texture would make it incomplete and sample black).
#include "runner/gl/gl_backend.h"

namespace shadecheck::runner::gl {

namespace {

GLint wrap_mode(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case TextureWrap::Repeat:
      return GL_REPEAT;
    case TextureWrap::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

}  // namespace

bool upload_textures(const Api& api, Objects& objects, const DrawRequest& request,
                     Diagnostics& diagnostics) {
  for (const Texture& texture : request.textures) {
    const GLenum target = texture.cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    api.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + texture.unit));
    api.BindTexture(target, objects.texture());
    const std::size_t face_bytes =
        static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height) * 4;
    for (int face = 0; face < (texture.cube ? 6 : 1); ++face) {
      const GLenum image =
          texture.cube ? static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) : target;
      api.TexImage2D(image, 0, GL_RGBA8, texture.width, texture.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, texture.rgba.data() + face_bytes * face);
    }
    const GLint filter = texture.filter == TextureFilter::Linear ? GL_LINEAR : GL_NEAREST;
    api.TexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
    api.TexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
    api.TexParameteri(target, GL_TEXTURE_WRAP_S, wrap_mode(texture.wrap_s));
    api.TexParameteri(target, GL_TEXTURE_WRAP_T, wrap_mode(texture.wrap_t));
    if (!check(api, diagnostics, "uploading a texture")) {
      diagnostics.error("", 0, 0, "backend-texture",
                        "the driver refused the " + std::to_string(texture.width) + "x" +
                            std::to_string(texture.height) + " texture of unit " +
                            std::to_string(texture.unit));
      return false;
    }
  }
  api.ActiveTexture(GL_TEXTURE0);
  return true;
}

}  // namespace shadecheck::runner::gl
