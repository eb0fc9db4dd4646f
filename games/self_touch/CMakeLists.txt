# The self-touch game.
target_sources(egoreach_games PRIVATE self_touch_game.cpp)
