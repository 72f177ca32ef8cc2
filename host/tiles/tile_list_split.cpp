#include "host/tiles/tile_list_split.h"

namespace rc {

SplitTileLists splitByPath(const TileLists& lists, const std::vector<bool>& extended)
{
    SplitTileLists out;
    const std::size_t tiles = lists.offsets.empty() ? 0 : lists.offsets.size() - 1;
    out.offsets.reserve(tiles + 1);
    out.extended_offsets.reserve(tiles + 1);
    out.entries.reserve(lists.entries.size());
    out.offsets.push_back(0);
    out.extended_offsets.push_back(0);
    for (std::size_t t = 0; t < tiles; ++t) {
        for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k) {
            const rc_tile_entry& e = lists.entries[k];
            const bool takes_extended = e.sphere < extended.size() && extended[e.sphere];
            (takes_extended ? out.extended_entries : out.entries).push_back(e);
        }
        out.offsets.push_back(std::uint32_t(out.entries.size()));
        out.extended_offsets.push_back(std::uint32_t(out.extended_entries.size()));
    }
    return out;
}

} // namespace rc
