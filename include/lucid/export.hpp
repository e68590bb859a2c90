// LUCID_API marks what Lucid's libraries export. They are built with hidden
// symbol visibility, so a shared Lucid exports its public API and nothing of
// its internals (the stb implementations, private helpers).
#pragma once

#if defined(_WIN32)
#  define LUCID_API
#elif defined(__GNUC__) || defined(__clang__)
#  define LUCID_API __attribute__((visibility("default")))
#else
#  define LUCID_API
#endif
