// A file of an application that uses another stb_truetype beside Lucid
// (Debian's libstb, as Dear ImGui's font atlas does): it includes stb's own
// header, so its calls go by stb's names.
#include <stb/stb_truetype.h>

void* system_stbtt_init_font() { return reinterpret_cast<void*>(&stbtt_InitFont); }
