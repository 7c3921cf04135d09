// OSMesa headless context, opened at run time (dlopen) as a 3.3 core profile.
#include <dlfcn.h>

#include <vector>

#include <GL/osmesa.h>

#include "render/gl_context.h"

namespace gc {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) throw GlUnavailable("OSMesa: libOSMesa.so.8 not found (apt-get install libosmesa6)");
    create_ = reinterpret_cast<CreateFn>(dlsym(lib_, "OSMesaCreateContextAttribs"));
    makeCurrent_ = reinterpret_cast<MakeCurrentFn>(dlsym(lib_, "OSMesaMakeCurrent"));
    destroy_ = reinterpret_cast<DestroyFn>(dlsym(lib_, "OSMesaDestroyContext"));
    getProc_ = reinterpret_cast<GetProcFn>(dlsym(lib_, "OSMesaGetProcAddress"));
    if (!create_ || !makeCurrent_ || !destroy_ || !getProc_) {
      dlclose(lib_);
      throw GlUnavailable("OSMesa: the library lacks OSMesaCreateContextAttribs");
    }
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = create_(attribs, nullptr);
    if (!context_) {
      dlclose(lib_);
      throw GlUnavailable("OSMesa: could not create a 3.3 core context");
    }
    buffer_.assign(kSize * kSize * 4, 0);
  }
  ~OsMesaContext() override {
    destroy_(context_);
    dlclose(lib_);
  }
  void makeCurrent() override {
    // The renderer draws into framebuffer objects; the context buffer only has to exist.
    if (!makeCurrent_(context_, buffer_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, kSize, kSize))
      throw GlUnavailable("OSMesa: OSMesaMakeCurrent failed");
  }
  void* procAddress(const char* name) override { return reinterpret_cast<void*>(getProc_(name)); }
  std::string backend() const override { return "osmesa"; }

 private:
  using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
  using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using DestroyFn = void (*)(OSMesaContext);
  using GetProcFn = OSMESAproc (*)(const char*);
  static constexpr int kSize = 16;
  void* lib_ = nullptr;
  CreateFn create_ = nullptr;
  MakeCurrentFn makeCurrent_ = nullptr;
  DestroyFn destroy_ = nullptr;
  GetProcFn getProc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace gc
