// tinygltf from Debian's header (libtinygltf-dev), compiled here rather than linked: its images are
// decoded by motorka's own libpng/libjpeg-turbo decoder (gltf_loader.cpp sets the image loader), not
// the stb_image copy the packaged library carries, and the fuzz build instruments it.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
