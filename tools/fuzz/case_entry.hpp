#pragma once
// One untrusted case text through everything `cloglb check` does with it: the strict reader, the
// derived numbers, the safety checks and the printed report. A cloglb::Error (bad case, unsafe,
// unreadable file) is the expected answer to bad input; anything else escaping is a defect.
#include <string>

namespace cloglb::fuzz {

enum class Outcome { accepted, refused, defect };

// `defect` gets the message when the input ended in anything but a cloglb::Error or success.
Outcome check_untrusted_case(const std::string& text, std::string& defect);

}  // namespace cloglb::fuzz
