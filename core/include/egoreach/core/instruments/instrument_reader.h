#pragma once
// Reading an instrument definition file: a strict line format without Qt (the format and
// its rules in docs/instruments.md). One directive a line, '#' starts a comment line:
//
//   egoreach-instrument 1            the format and its version, first
//   id sus                           lower case letters, digits, '_'
//   version 1.0
//   kind questionnaire               or clinical-scale
//   citation Brooke J. (1996) ...    free text, one line
//   licence ...
//   wording own                      own (our words) or official (the authors')
//   unconfirmed the response scale   zero or more: what the sources leave unconfirmed
//   scale 1 5                        the answer range of the items declared after it
//   item q2 reversed                 an item, optionally "reversed" and "range MIN MAX"
//   credit a1 3 a2 a3                when a1 is answered 3, a2 and a3 are credited 3
//   score total sum q1 q2 times 2.5 plus -25
//                                    sum or mean of items (scored, reversed where marked)
//                                    or of scores defined above, then x times + plus
//   text en q1 I would use it often  a text: language, key (title, an item, anchor.N or
//                                    ITEM.anchor.N), the text to the end of the line
//
// Everything is checked: unknown directives, duplicate ids, ranges, answers a rule or a
// text refers to, an item or the title without its English text. Errors say where:
// "<file>:<line>: item 'q3': range 5 4 is empty".

#include <string>
#include <string_view>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/result.h"

namespace egoreach::instruments {

// A definition holds at most 1 MiB, 16 KiB a line (an official wording with its
// translations is a few tens of kilobytes).
inline constexpr std::size_t kMaxDefinitionBytes = 1 << 20;
inline constexpr std::size_t kMaxDefinitionLineBytes = 16 << 10;

// `source` names the text in messages (its file name).
Result<Instrument> parse_instrument(std::string_view text, std::string_view source);
Result<Instrument> read_instrument_file(const std::string& path);

}  // namespace egoreach::instruments
