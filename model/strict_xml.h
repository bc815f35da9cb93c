#pragma once
/// The rules of XML 1.0 well-formedness that tinyxml2 does not enforce, so
/// that what our readers accept every strict parser accepts too (libxml2's
/// xmllint, Python's xml.etree, XML editors): a file that is text and starts
/// with markup, UTF-8 (the only encoding the readers take), no control
/// characters but tab, line feed and carriage return, the <?xml ...?>
/// declaration only at the very start, no "--" inside a comment nor a comment
/// ending in "-", every '&' starting a character or predefined entity
/// reference (&amp; &lt; &gt; &quot; &apos; &#N; &#xN;), and no '<' inside an
/// attribute value. What tinyxml2 does check (nesting, matching tags, quoted
/// and unrepeated attributes, one root) is left to it.
#include <string>

namespace catapult {

/// Throws InputError(file, line, what is wrong and what to write instead)
/// for the first breach of the rules above in `text`.
void requireStrictXml(const std::string& text, const std::string& file);

/// The bytes of the file at `path`; `what` names it in the messages. Throws
/// InputError if it is not a regular file (a folder, a device such as
/// /dev/zero) or cannot be read.
std::string readXmlFile(const std::string& path, const std::string& what);

/// The text of the XML file at `path`, checked by requireStrictXml. `what`
/// names the file in the messages ("model file", "study file"). Throws
/// InputError if it cannot be read.
std::string readStrictXmlFile(const std::string& path, const std::string& what);

}  // namespace catapult
