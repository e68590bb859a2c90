#include "text/column_clip.hpp"

#include <algorithm>
#include <cstddef>

namespace lucid {

void clip_contours_to_columns(std::vector<OutlinePoint>& points, std::vector<int>& lengths, float x0, float x1) {
    std::vector<OutlinePoint> out;
    out.reserve(points.size());
    std::size_t start = 0;
    for (int& length : lengths) {
        const std::size_t n = static_cast<std::size_t>(length), first = out.size();
        auto push = [&](OutlinePoint p) {  // an edge ending on a side would repeat its crossing
            if (out.size() == first || out.back().x != p.x || out.back().y != p.y) out.push_back(p);
        };
        for (std::size_t k = 0; k < n; ++k) {
            // The edge a -> b (the first one closes the contour), its crossings of
            // x0 and x1 in the order it meets them, then b.
            const OutlinePoint a = points[start + (k == 0 ? n - 1 : k - 1)], b = points[start + k];
            struct Crossing {
                float t, x;
            } cross[2];
            int crossings = 0;
            for (const float x : {x0, x1}) {
                if ((a.x < x && b.x > x) || (a.x > x && b.x < x)) cross[crossings++] = {(x - a.x) / (b.x - a.x), x};
            }
            if (crossings == 2 && cross[1].t < cross[0].t) std::swap(cross[0], cross[1]);
            for (int c = 0; c < crossings; ++c) push({cross[c].x, a.y + cross[c].t * (b.y - a.y)});
            push({std::clamp(b.x, x0, x1), b.y});
        }
        start += n;
        length = static_cast<int>(out.size() - first);
    }
    points = std::move(out);
}

}  // namespace lucid
