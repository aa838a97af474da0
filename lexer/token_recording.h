#pragma once
// The tokens of a file from one place on, lexed once and kept. Loops and macros read the same text
// again at every iteration and call; reading it back from a recording costs a copy instead of a lex.
// Lexing depends on nothing but the position, so a recording gives exactly the tokens a fresh lexer
// would, in the same order, and raises the same errors at the same points (it lexes on demand).

#include "lexer/lexer.h"
#include "lexer/source.h"
#include "lexer/token.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace povtrace {

class TokenRecording {
public:
    TokenRecording(const SourceManager& sources, SourceLocation start) : frontier_(sources, start) {}

    // Token `index` (0 is the token at the start), lexed now if it is the next one not yet recorded.
    // Only the next one is: readers go forward one token at a time. nullptr when recording it would
    // pass `budget` (tokens that may still be recorded, lowered by one for each); the reader then
    // lexes on by itself from frontier().
    const Token* at(std::size_t index, std::size_t& budget) {
        if (index < size_) return &slot(index);
        if (budget == 0) return nullptr;
        if ((size_ & (kChunkSize - 1)) == 0) chunks_.push_back(std::make_unique<Token[]>(kChunkSize));
        Token& token = slot(size_);
        token = frontier_.next();
        ++size_;
        --budget;
        return &token;
    }
    // Token `index` if it is recorded already, else nullptr.
    const Token* recorded(std::size_t index) const { return index < size_ ? &slot(index) : nullptr; }
    // A lexer placed right after the last token recorded.
    const Lexer& frontier() const { return frontier_; }
    std::size_t size() const { return size_; }

private:
    // Chunks of a fixed size, which never move: a reader holds on to a token while the recording grows.
    static constexpr std::size_t kChunkSize = 256;
    Token& slot(std::size_t index) const { return chunks_[index / kChunkSize][index % kChunkSize]; }

    std::vector<std::unique_ptr<Token[]>> chunks_;
    std::size_t size_ = 0;
    Lexer frontier_;
};

}  // namespace povtrace
