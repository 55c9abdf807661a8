#include "tfs/core/json_error.h"

#include <cctype>

namespace tfs {

namespace {

bool allDigits(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

std::string unescape(const std::string& token) {
    std::string out;
    for (std::size_t i = 0; i < token.size(); ++i) {
        if (token[i] == '~' && i + 1 < token.size() &&
            (token[i + 1] == '0' || token[i + 1] == '1')) {
            out += token[i + 1] == '0' ? '~' : '/';
            ++i;
        } else {
            out += token[i];
        }
    }
    return out;
}

// nlohmann names types "number", "string", "array", "object", "boolean", "null".
std::string withArticle(const std::string& type) {
    if (type == "null") return "null";
    if (type == "array" || type == "object") return "an " + type;
    return "a " + type;
}

std::string plainProblem(const std::string& text) {
    const std::string mustBe = "type must be ";
    const std::string butIs = ", but is ";
    if (text.rfind(mustBe, 0) == 0) {
        const std::size_t comma = text.find(butIs);
        if (comma != std::string::npos) {
            const std::string expected = text.substr(mustBe.size(), comma - mustBe.size());
            const std::string got = text.substr(comma + butIs.size());
            return "expected " + withArticle(expected) + ", got " + withArticle(got);
        }
    }
    return text;
}

}  // namespace

std::string jsonFieldPath(const std::string& pointer) {
    std::string path;
    std::size_t start = pointer.empty() || pointer[0] != '/' ? 0 : 1;
    while (start <= pointer.size() && !pointer.empty()) {
        const std::size_t slash = pointer.find('/', start);
        const std::string token = unescape(
            pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
        if (allDigits(token))
            path += "[" + token + "]";
        else
            path += (path.empty() ? "" : ".") + token;
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return path;
}

std::string jsonErrorMessage(const std::string& libraryMessage) {
    std::string s = libraryMessage;
    if (s.rfind("[json.exception.", 0) == 0) {
        const std::size_t tag = s.find("] ");
        if (tag != std::string::npos) s = s.substr(tag + 2);
    }
    std::string field;
    if (!s.empty() && s[0] == '(') {
        const std::size_t close = s.find(") ");
        if (close != std::string::npos) {
            field = jsonFieldPath(s.substr(1, close - 1));
            s = s.substr(close + 2);
        }
    }
    s = plainProblem(s);
    if (s.size() > 160) s = s.substr(0, 157) + "...";
    return field.empty() ? s : field + ": " + s;
}

}  // namespace tfs
