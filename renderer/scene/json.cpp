// SPDX-License-Identifier: Apache-2.0
#include "scene/json.h"

#include <glint/memory.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace glint::json {

const char* typeName(Type type) {
    switch (type) {
        case Type::Null:
            return "null";
        case Type::Bool:
            return "bool";
        case Type::Number:
            return "number";
        case Type::String:
            return "string";
        case Type::Array:
            return "array";
        case Type::Object:
            return "object";
    }
    return "?";
}

const Value* Value::find(std::string_view key) const {
    for (const Member& m : object)
        if (m.key == key) return &m.value;
    return nullptr;
}

namespace {

// Deep nesting is never meaningful in a scene and would overflow the stack of a recursive parser.
constexpr int kMaxDepth = 256;

class Parser {
  public:
    Parser(std::string_view text, const std::string& file)
        : text_(text),
          file_(file),
          // A vector's growth may double what its values hold; each value keeps a copy of the
          // file name (on the heap past the short-string buffer).
          valueBytes_(2 * sizeof(Value) + (file.size() > 15 ? file.size() + 1 : 0)),
          budget_(memoryBudget()) {}

    Value parseDocument() {
        skipSpace();
        Value v = parseValue(0);
        skipSpace();
        if (pos_ < text_.size()) fail("unexpected text after the end of the document");
        return v;
    }

  private:
    FileLoc here() const { return {file_, line_, column_}; }
    [[noreturn]] void fail(const std::string& message) const { throwError(here(), message); }

    char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
    bool atEnd() const { return pos_ >= text_.size(); }
    char advance() {
        char c = text_[pos_++];
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        return c;
    }

    void skipSpace() {
        while (!atEnd()) {
            char c = peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                advance();
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
                // Line comments are an extension: scene files are written by hand.
                while (!atEnd() && peek() != '\n') advance();
            } else {
                break;
            }
        }
    }

    void expectLiteral(std::string_view word) {
        for (char c : word) {
            if (peek() != c) fail("invalid literal, expected '" + std::string(word) + "'");
            advance();
        }
    }

    Value parseValue(int depth) {
        if (depth > kMaxDepth) fail("nesting deeper than " + std::to_string(kMaxDepth));
        // The values a document holds (numbers of a mesh written inline) cost some hundred
        // bytes each: a big file is refused at the value past the budget, before it is held.
        held_ = addBytes(held_, valueBytes_);
        if (held_ > budget_)
            fail(memoryBudgetExceeded(held_, "the document's values up to here (" +
                                                 std::to_string(held_ / valueBytes_) + ")"));
        Value v;
        v.loc = here();
        if (atEnd()) fail("unexpected end of file, expected a value");
        char c = peek();
        if (c == '{') {
            v.type = Type::Object;
            parseObject(v, depth);
        } else if (c == '[') {
            v.type = Type::Array;
            parseArray(v, depth);
        } else if (c == '"') {
            v.type = Type::String;
            v.string = parseString();
        } else if (c == 't') {
            expectLiteral("true");
            v.type = Type::Bool;
            v.boolean = true;
        } else if (c == 'f') {
            expectLiteral("false");
            v.type = Type::Bool;
        } else if (c == 'n') {
            expectLiteral("null");
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            v.type = Type::Number;
            parseNumber(v);
        } else {
            fail(std::string("unexpected character '") + c + "', expected a value");
        }
        return v;
    }

    void parseObject(Value& v, int depth) {
        advance();  // {
        skipSpace();
        if (peek() == '}') {
            advance();
            return;
        }
        for (;;) {
            skipSpace();
            if (peek() != '"') fail("expected a quoted key");
            Member m;
            m.keyLoc = here();
            m.key = parseString();
            for (const Member& other : v.object)
                if (other.key == m.key)
                    throwError(m.keyLoc, "duplicate key '" + m.key + "' (first at line " +
                                             std::to_string(other.keyLoc.line) + ")");
            skipSpace();
            if (peek() != ':') fail("expected ':' after key '" + m.key + "'");
            advance();
            skipSpace();
            m.value = parseValue(depth + 1);
            v.object.push_back(std::move(m));
            skipSpace();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == '}') {
                advance();
                return;
            }
            fail(atEnd() ? "unexpected end of file, expected ',' or '}'" : "expected ',' or '}'");
        }
    }

    void parseArray(Value& v, int depth) {
        advance();  // [
        skipSpace();
        if (peek() == ']') {
            advance();
            return;
        }
        for (;;) {
            skipSpace();
            v.array.push_back(parseValue(depth + 1));
            skipSpace();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == ']') {
                advance();
                return;
            }
            fail(atEnd() ? "unexpected end of file, expected ',' or ']'" : "expected ',' or ']'");
        }
    }

    static void appendUtf8(std::string& out, uint32_t cp) {
        if (cp < 0x80) {
            out += char(cp);
        } else if (cp < 0x800) {
            out += char(0xC0 | (cp >> 6));
            out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += char(0xE0 | (cp >> 12));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        } else {
            out += char(0xF0 | (cp >> 18));
            out += char(0x80 | ((cp >> 12) & 0x3F));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        }
    }

    uint32_t parseHex4() {
        uint32_t cp = 0;
        for (int i = 0; i < 4; ++i) {
            char h = atEnd() ? '\0' : advance();
            cp <<= 4;
            if (h >= '0' && h <= '9')
                cp |= uint32_t(h - '0');
            else if (h >= 'a' && h <= 'f')
                cp |= uint32_t(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                cp |= uint32_t(h - 'A' + 10);
            else
                fail("invalid \\u escape");
        }
        return cp;
    }

    std::string parseString() {
        advance();  // opening quote
        std::string out;
        for (;;) {
            if (atEnd()) fail("unterminated string");
            char c = advance();
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (atEnd()) fail("unterminated string");
            char e = advance();
            switch (e) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    uint32_t cp = parseHex4();
                    if (cp >= 0xD800 && cp < 0xDC00) {
                        if (peek() != '\\') fail("unpaired surrogate in \\u escape");
                        advance();
                        if (peek() != 'u') fail("unpaired surrogate in \\u escape");
                        advance();
                        uint32_t lo = parseHex4();
                        if (lo < 0xDC00 || lo >= 0xE000) fail("invalid surrogate pair");
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default:
                    fail(std::string("invalid escape '\\") + e + "'");
            }
        }
    }

    void parseNumber(Value& v) {
        size_t start = pos_;
        bool integer = true;
        if (peek() == '-') advance();
        if (!(peek() >= '0' && peek() <= '9')) fail("invalid number");
        if (peek() == '0') {
            advance();  // JSON allows no leading zeros: what follows is not part of the number
        } else {
            while (peek() >= '0' && peek() <= '9') advance();
        }
        if (peek() == '.') {
            integer = false;
            advance();
            if (!(peek() >= '0' && peek() <= '9'))
                fail("invalid number: digits expected after '.'");
            while (peek() >= '0' && peek() <= '9') advance();
        }
        if (peek() == 'e' || peek() == 'E') {
            integer = false;
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (!(peek() >= '0' && peek() <= '9')) fail("invalid number: exponent expected");
            while (peek() >= '0' && peek() <= '9') advance();
        }
        std::string_view digits = text_.substr(start, pos_ - start);
        double value = 0;
        auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (ec == std::errc::result_out_of_range || !std::isfinite(value))
            throwError(v.loc, "number '" + std::string(digits) + "' is out of range");
        if (ec != std::errc() || ptr != digits.data() + digits.size())
            throwError(v.loc, "invalid number '" + std::string(digits) + "'");
        v.number = value;
        v.isInteger = integer;
    }

    std::string_view text_;
    const std::string& file_;
    size_t pos_ = 0;
    int line_ = 1, column_ = 1;
    uint64_t valueBytes_, budget_, held_ = 0;
};

}  // namespace

Value parse(std::string_view text, const std::string& fileName) {
    return Parser(text, fileName).parseDocument();
}

Value parseFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwError(FileLoc{path}, std::string("cannot open file: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throwError(FileLoc{path}, "read error");
    return parse(ss.str(), path);
}

}  // namespace glint::json
