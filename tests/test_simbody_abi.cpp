// Our code and the Simbody library agree on Simbody's class layouts. The
// library's headers give CacheEntryInfo extra members unless NDEBUG is
// defined, and Debian builds the library without it; code compiled with
// NDEBUG then indexes the library's cache entries with the wrong stride
// (every discrete variable's update walks them), reading and writing the
// wrong memory. Read back through the headers' inline accessors, four cache
// entries give their own values only when the layouts agree (with NDEBUG
// this test crashes).
#include <Simbody.h>
#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace SimTK;

TEST(SimbodyAbi, CacheEntriesReadBackThroughTheInlineAccessorsAsTheLibraryWroteThem) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    system.realizeTopology();
    State s = system.getDefaultState();
    const SubsystemIndex sub = forces.getMySubsystemIndex();
    std::vector<CacheEntryIndex> entries;
    for (int k = 0; k < 4; ++k) entries.push_back(s.allocateLazyCacheEntry(sub, Stage::Topology, new Value<int>(100 + k)));
    for (int k = 0; k < 4; ++k) EXPECT_EQ(Value<int>::downcast(s.updCacheEntry(sub, entries[k])).get(), 100 + k) << k;
#ifdef NDEBUG
    ADD_FAILURE() << "compiled with NDEBUG: the build must leave it out (CMakeLists.txt)";
#endif
}

}  // namespace
