// SPDX-License-Identifier: Apache-2.0
#include "scene/pov/lexer.h"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>

namespace glint::pov {

namespace {

class Lexer {
  public:
    Lexer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

    std::shared_ptr<const TokenList> run() {
        auto out = std::make_shared<TokenList>();
        for (;;) {
            skipSpaceAndComments();
            Token t;
            t.loc = here();
            if (i_ >= s_.size()) {
                t.kind = Token::Kind::End;
                out->push_back(std::move(t));
                return out;
            }
            char c = s_[i_];
            if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
                t.kind = Token::Kind::Identifier;
                t.text = word();
            } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                       (c == '.' && i_ + 1 < s_.size() &&
                        std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))) {
                t.kind = Token::Kind::Number;
                t.number = number(t.loc, &t.text);
            } else if (c == '"') {
                t.kind = Token::Kind::String;
                t.text = string(t.loc);
            } else if (c == '#') {
                advance();
                while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) advance();
                if (i_ >= s_.size() || !std::isalpha(static_cast<unsigned char>(s_[i_])))
                    throwError(t.loc, "expected a directive name after '#'");
                t.kind = Token::Kind::Directive;
                t.text = word();
            } else {
                t.kind = Token::Kind::Symbol;
                t.text = symbol(t.loc);
            }
            out->push_back(std::move(t));
        }
    }

  private:
    FileLoc here() const { return {file_, line_, int(i_ - lineStart_) + 1}; }

    void advance() {
        if (s_[i_] == '\n') {
            ++line_;
            lineStart_ = i_ + 1;
        }
        ++i_;
    }

    void skipSpaceAndComments() {
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (std::isspace(static_cast<unsigned char>(c)) || c == '\x1a') {
                advance();
            } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
                while (i_ < s_.size() && s_[i_] != '\n') advance();
            } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
                // POV-Ray's block comments nest.
                FileLoc start = here();
                int depth = 0;
                do {
                    if (i_ + 1 >= s_.size()) throwError(start, "unterminated /* comment");
                    if (s_[i_] == '/' && s_[i_ + 1] == '*') {
                        ++depth;
                        advance();
                    } else if (s_[i_] == '*' && s_[i_ + 1] == '/') {
                        --depth;
                        advance();
                    }
                    advance();
                } while (depth > 0);
            } else {
                return;
            }
        }
    }

    std::string word() {
        size_t start = i_;
        while (i_ < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
            advance();
        return s_.substr(start, i_ - start);
    }

    double number(const FileLoc& loc, std::string* text) {
        size_t start = i_;
        auto digits = [&] {
            while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) advance();
        };
        digits();
        if (i_ < s_.size() && s_[i_] == '.') {
            advance();
            digits();
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            size_t save = i_;
            advance();
            if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) advance();
            if (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
                digits();
            else
                i_ = save;  // "2e" is 2 followed by the identifier e
        }
        *text = s_.substr(start, i_ - start);
        double v = 0;
        auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
        if (ec != std::errc() || ptr != text->data() + text->size())
            throwError(loc, "malformed number '" + *text + "'");
        return v;
    }

    std::string string(const FileLoc& loc) {
        advance();
        std::string out;
        for (;;) {
            if (i_ >= s_.size() || s_[i_] == '\n') throwError(loc, "unterminated string");
            char c = s_[i_];
            advance();
            if (c == '"') return out;
            if (c == '\\' && i_ < s_.size()) {
                char e = s_[i_];
                advance();
                switch (e) {
                    case 'n':
                        out += '\n';
                        break;
                    case 't':
                        out += '\t';
                        break;
                    case 'r':
                        out += '\r';
                        break;
                    case 'a':
                        out += '\a';
                        break;
                    case 'b':
                        out += '\b';
                        break;
                    case 'f':
                        out += '\f';
                        break;
                    case 'v':
                        out += '\v';
                        break;
                    case '\\':
                        out += '\\';
                        break;
                    case '"':
                        out += '"';
                        break;
                    case '\'':
                        out += '\'';
                        break;
                    // Windows paths in strings ("C:\povray\..."): POV-Ray keeps unknown escapes.
                    default:
                        out += '\\';
                        out += e;
                }
            } else {
                out += c;
            }
        }
    }

    std::string symbol(const FileLoc& loc) {
        char c = s_[i_];
        char n = i_ + 1 < s_.size() ? s_[i_ + 1] : '\0';
        if ((c == '<' || c == '>' || c == '!') && n == '=') {
            advance();
            advance();
            return {c, '='};
        }
        static constexpr std::string_view kSingle = "{}()[]<>,;.+-*/=?:!&|";
        if (kSingle.find(c) == std::string_view::npos)
            throwError(loc, std::string("unexpected character '") + c + "'");
        advance();
        return {c};
    }

    const std::string& s_;
    const std::string& file_;
    size_t i_ = 0, lineStart_ = 0;
    int line_ = 1;
};

}  // namespace

std::shared_ptr<const TokenList> tokenize(const std::string& text, const std::string& file) {
    return Lexer(text, file).run();
}

std::shared_ptr<const TokenList> tokenizeFile(const std::string& path, const FileLoc& from) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwError(from, "cannot read '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    std::string text = std::move(ss).str();

    // The include files most scenes read (colors.inc, textures.inc: thousands of tokens) are
    // the same from one scene to the next, and a process that imports many scenes (the tests,
    // a fuzzer, a farm worker) tokenised them again for each. Tokens are kept per path with
    // the text they came from, and reused only while the file still holds that text: reading a
    // file is cheap next to tokenising it, and a timestamp can miss a rewrite within its tick.
    struct Cached {
        std::string text;
        std::shared_ptr<const TokenList> tokens;
    };
    // Enough for every include file of POV-Ray's own scenes; past it the cache starts over
    // rather than grow with every path a long-running process reads.
    constexpr size_t kMaxCachedFiles = 256;
    static std::mutex mutex;
    static std::unordered_map<std::string, Cached> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(path);
        if (it != cache.end() && it->second.text == text) return it->second.tokens;
    }
    std::shared_ptr<const TokenList> tokens = tokenize(text, path);
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= kMaxCachedFiles) cache.clear();
    cache[path] = Cached{std::move(text), tokens};
    return tokens;
}

std::string describe(const Token& t) {
    switch (t.kind) {
        case Token::Kind::End:
            return "end of file";
        case Token::Kind::String:
            return "string \"" + t.text + "\"";
        case Token::Kind::Directive:
            return "'#" + t.text + "'";
        default:
            return "'" + t.text + "'";
    }
}

}  // namespace glint::pov
