#pragma once
// Base64 (RFC 4648, standard alphabet, with padding): the encoding of the binary arrays of VTK XML
// files (output/vtu_writer.hpp).
#include <cstddef>
#include <span>
#include <string>

namespace wheelsoil {

// Appends the base64 of the bytes of `head` followed by those of `tail`, as of one byte string:
// a binary VTK data block is its byte count followed by the values, encoded together, and the
// values are read where they lie (no copy into one buffer first).
void append_base64(std::string& out, std::span<const unsigned char> head,
                   std::span<const unsigned char> tail = {});

}  // namespace wheelsoil
