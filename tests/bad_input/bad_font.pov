// A text whose font file is not a TrueType font: a clean error at the font name, not a crash.
text { ttf "not_a_font.ttf", "ABC", 1, 0 }
