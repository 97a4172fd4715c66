#pragma once
// Strict numbers for OBJ text (internal to io/detail/obj_reader.cpp).
//
// tinyobjloader parses numbers leniently: "nan", "abc", "0x10" or an empty field become 0 and trailing text
// is cut off ("1,9" reads as 1), so a typo changes the hull without a word. Its number parser cannot be
// configured, so the numeric fields of the lines that carry geometry (`v`, `vn`, `vt`, `f`) are checked with
// the readers' one parser (io/detail/text_number.hpp) before the text is handed to tinyobjloader, which still
// does the structure (groups, faces, triangulation).
#include <string>
#include <string_view>

namespace icetank::detail {

// Throws InputError naming `path`, the line, the field and what is expected at the first bad numeric field:
// `v` x y z [w | r g b] finite numbers; `vn` 3 and `vt` 1 to 3 finite numbers; `f` corners v, v/vt, v//vn or
// v/vt/vn of non-zero integers. Other lines are left to tinyobjloader. Text after '#' is a comment.
void checkObjNumbers(std::string_view text, const std::string& path);

}  // namespace icetank::detail
