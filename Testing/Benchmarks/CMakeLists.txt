# Benchmark programs: one per stage, figures reported in the issues' closing notes.
