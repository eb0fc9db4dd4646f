# The air-target reaching game.
target_sources(egoreach_games PRIVATE
  adaptive_difficulty.cpp
  reach_target.cpp
  reaching_game.cpp
)
