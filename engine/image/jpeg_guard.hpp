#pragma once
// What Debian 12's stb_image (2.27) does not check before it decodes a JPEG, checked here first:
// a Huffman table (DHT) of more than 256 codes makes stbi__build_huffman write past its arrays
// (fuzz_texture found it; stb_image 2.28 checks it). Returns an error text, empty when the
// JPEG's tables are sound or the bytes are not a JPEG.
#include <string>

namespace motorka {

std::string jpegHuffmanProblem(const std::string& bytes);

}  // namespace motorka
