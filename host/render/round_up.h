// `value` rounded up to a whole number of `multiple`s: a row padded to the lanes, a global
// size padded to the work-group.
#pragma once

namespace rc {

constexpr unsigned roundUp(unsigned value, unsigned multiple)
{
    return (value + multiple - 1) / multiple * multiple;
}

} // namespace rc
