ifl_add_module(NAME eval
  SRCS episode_key.cc episode_summary.cc feedback_noise.cc grid.cc metrics.cc
       pose_noise.cc progress_bar.cc results_store.cc runner.cc
  MODULES core sim
  LIBS SQLite::SQLite3 Threads::Threads)
