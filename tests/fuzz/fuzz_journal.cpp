// libFuzzer: the crash journal of edit changes (replay, and opening it for appending).
#include "fuzz_support.h"
#include "io/edit_journal.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = augmap::fuzz::writeInput("edits.journal", augmap::fuzz::asText(data, size));
    try {
        const augmap::JournalReplay r = augmap::EditJournal::replay(path);
        if (r.resolution <= 0.0) return 0;  // an empty journal: nothing to restore or append to
        augmap::EditLayer layer(r.resolution);
        r.applyTo(layer);
        augmap::EditJournal j(path, r.resolution);
        const augmap::EditChange c{{1, 2}, 100};
        (void)j.append(1.0, {&c, 1});
    } catch (const augmap::InputError&) {
    }
    return 0;
}
