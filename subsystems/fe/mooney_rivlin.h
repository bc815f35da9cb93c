#pragma once
/// (being written)

namespace catapult::fe {}
