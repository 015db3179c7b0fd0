#pragma once
// A walk over an EXR file's header before OpenEXR sees it (a pure function over the bytes; nothing else is EXR here).
#include <cstddef>
#include <span>
#include <string>

#include "sosvr/core/data/image_io.hpp"

namespace sosvr {

// OpenEXR allocates from its header before any check of ours can run: each attribute at the size the file claims,
// and tables sized by the data window (a 413-byte file claiming 3276803 columns took it 5.9 s under ASan). So the
// header is walked first: no attribute may be larger than the bytes after it, and the data window must be within
// the limits. Layout: magic, version, then per part attributes (name\0 type\0 int32 size, value) ended by an empty
// name; a multi-part file ends with an empty header.
// OpenEXR's readers of typed attributes read what their type holds, not the size the header gives: a channel list
// runs to its empty name, a preview to its width × height, a fixed-size value to its size. Where the two differ,
// OpenEXR goes on reading from the wrong place, and what it takes there for the next attribute's size it allocates
// (a 335-byte file found by fuzz_image asked for 1.7 GB). So a typed attribute must fill exactly its stated size.

/// Throws sosvr::Error naming `name` for an attribute larger than the file, a typed attribute whose content does
/// not fill its stated size, or a data window outside `limits`. Anything that is not EXR, or is cut short, passes:
/// OpenEXR reports those itself without allocating.
void checkExrHeader(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits);

}  // namespace sosvr
