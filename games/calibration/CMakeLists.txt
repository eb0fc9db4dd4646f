# The calibration game.
target_sources(egoreach_games PRIVATE calibration_game.cpp)
