# The examples (docs/embedding.md "The example program"): morph_draw, a
# renderer that embeds morph, run by the tests (tests/examples, label gpu).
add_subdirectory(morph_draw)
# morph_crowd: 64 members of one morph in one instance call per frame.
add_subdirectory(morph_crowd)
