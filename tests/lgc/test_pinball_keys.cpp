// PINBALL on a bare LGC: keys in on channel 15, the display out on channel 10 as relay words.
// Truths: Luminary 099's RELTAB and noun-table scale-factor classes (the listing), the erasable
// word a display shows read back in double (read_dp, a second method), the clock's own count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "dsky_support.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/programs/pinball_display.hpp"
#include "lgc/programs/pinball_nouns.hpp"

namespace lgc {
namespace {

using test::Dsky;
namespace ds = io::dsky;
namespace pb = programs::pinball;

// Luminary 099 T4RUPT_PROGRAM, RELTAB: relay word code in the upper 4 bits, the digit's relay
// code in the lower 5, for the digits 0..9 in order.
constexpr std::uint16_t kReltab[10] = {004025, 010003, 014031, 020033, 024017, 030036, 034034, 040023, 044035, 050037};

TEST(PinballRelay, DigitCodesAreLuminarysReltab) {
  for (int d = 0; d < 10; ++d) EXPECT_EQ(ds::kDigitCode[d], kReltab[d] & 037) << d;
  // A relay word round trip: row 7 with R1's + sign, digits 4 and 2.
  const std::uint16_t w = ds::relay_word(7, static_cast<std::uint16_t>(ds::kBBit | (ds::kDigitCode[4] << 5) | ds::kDigitCode[2]));
  EXPECT_EQ(w >> 11, 7);
  EXPECT_EQ(ds::digit_char(ds::c_of(w)), '4');
  EXPECT_EQ(ds::digit_char(ds::d_of(w)), '2');
}

// The display after `keys`, given time for DSPOUT to send every row (one a 20 ms T4RUPT).
ds::Decoded after(Dsky& d, const std::string& keys, double settle_s = 0.5) {
  d.keys(keys);
  d.run_s(settle_s);
  return d.shown();
}

TEST(Pinball, V06N36ShowsTheClock) {
  Dsky d;
  // The mission clock at 1 h 02 min 03.45 s (TIME2/TIME1 as one DP of centiseconds).
  const std::int64_t t0 = 372345;
  d.c.erasable().write(addr::kTime2, static_cast<word_t>(t0 >> 14));
  d.c.erasable().write(addr::kTime1, static_cast<word_t>(t0 & 037777));
  d.run_s(0.2);
  const std::int64_t e_frame = d.frame + 6;  // V 0 6 N 3 6 then E
  const auto s = after(d, "V06N36E");
  EXPECT_EQ(s.verb, "06");
  EXPECT_EQ(s.noun, "36");
  EXPECT_EQ(s.r1, "+00001");
  EXPECT_EQ(s.r2, "+00002");
  // R3 is 0SS.ss: the clock when CHARIN formed it, within the frame of the ENTR key.
  const int shown_cs = std::stoi(s.r3.substr(1));
  EXPECT_GE(shown_cs, (t0 + e_frame) % 6000);
  EXPECT_LE(shown_cs, (t0 + e_frame + 2) % 6000);
  EXPECT_FALSE(d.pin->opr_err());
}

TEST(Pinball, UnknownVerbOrNounAndStrayKeysLightOprErr) {
  Dsky d;
  d.run_s(0.2);
  after(d, "V07E");
  EXPECT_TRUE(d.pin->opr_err()) << "V07 is not a verb";
  after(d, "R");
  EXPECT_FALSE(d.pin->opr_err()) << "RSET puts it out";
  after(d, "V06N17E");
  EXPECT_TRUE(d.pin->opr_err()) << "N17 is a spare noun";
  after(d, "R5");
  EXPECT_TRUE(d.pin->opr_err()) << "a digit with no verb or noun to take it";
  after(d, "RV06N09E");
  EXPECT_TRUE(d.pin->opr_err()) << "N09 is octal only: a decimal verb alarms";
  EXPECT_GE(d.pin->counts().opr_errors, 4);
}

TEST(Pinball, V05N09ShowsTheAlarmCodesAndTheProgLamp) {
  Dsky d;
  d.run_s(0.2);
  d.c.start_job({"ALARMER", 10, false, [](Context& ctx) {
                   ctx.alarm(1202);
                   return Step::done();
                 }});
  d.run_s(0.5);
  EXPECT_TRUE(d.shown().prog_lamp);
  const auto s = after(d, "V05N09E");
  EXPECT_EQ(s.r1, " 01202");  // octal, no sign
  EXPECT_EQ(s.r2, " 00000");
  EXPECT_TRUE(after(d, "R").prog_lamp == false);
}

// The SF classes of Luminary's noun table (PINBALL_NOUN_TABLES, "SF CONSTANT CODE NUMBER"): the
// digits after the point and the unit each class shows.
TEST(PinballNouns, ScalesFollowLuminarysClasses) {
  const std::map<std::string, std::pair<int, std::string>> luminary = {
      {"VELOCITY3", {1, "ft/s"}},         // XXXX.X FT/SEC
      {"POSITION5", {2, "nm"}},           // XXX.XX NAUTICAL MILES
      {"POSITION4", {1, "nm"}},           // XXXX.X NAUTICAL MILES
      {"POSITION7", {1, "nm"}},           // XXXX.X NAUT MI
      {"COMPUTED ALTITUDE", {0, "ft"}},   // XXXXX. FEET
      {"DP DEGREES (360)", {2, "deg"}},   // XXX.XX DEG
      {"CDU DEGREES", {2, "deg"}},        // XXX.XX
  };
  // Luminary's component classes for the nouns (NNTYPTAB comments).
  const std::map<int, std::vector<std::string>> classes = {
      {54, {"POSITION5", "VELOCITY3", "DP DEGREES (360)"}}, {68, {"POSITION7", "MIN/SEC", "COMPUTED ALTITUDE"}},
      {76, {"VELOCITY3", "VELOCITY3", "POSITION4"}},        {77, {"MIN/SEC", "VELOCITY3"}},
      {20, {"CDU DEGREES", "CDU DEGREES", "CDU DEGREES"}},  {18, {"CDU DEGREES", "CDU DEGREES", "CDU DEGREES"}},
      {9, {"OCTAL ONLY", "OCTAL ONLY", "OCTAL ONLY"}},      {36, {"HMS", "HMS", "HMS"}},
      {33, {"HMS", "HMS", "HMS"}},                          {34, {"HMS", "HMS", "HMS"}},
      {65, {"HMS", "HMS", "HMS"}},
      {62, {"VELOCITY3", "VELOCITY3", "COMPUTED ALTITUDE"}},  // the bench's ascent monitor (docs/lgc-dsky.md)
  };
  for (const auto& n : pb::noun_table()) {
    ASSERT_TRUE(classes.count(n.number)) << "N" << n.number << " is not checked";
    const auto& want = classes.at(n.number);
    ASSERT_EQ(static_cast<int>(want.size()), n.components) << "N" << n.number;
    for (int i = 0; i < n.components; ++i) {
      EXPECT_EQ(want[static_cast<std::size_t>(i)], n.c[i].sf) << "N" << n.number << " component " << i;
      const auto it = luminary.find(n.c[i].sf);
      if (it == luminary.end()) continue;
      EXPECT_EQ(it->second.first, n.c[i].decimals) << "N" << n.number << " " << n.c[i].sf;
      EXPECT_EQ(it->second.second, n.c[i].unit) << "N" << n.number << " " << n.c[i].sf;
    }
  }
}

// A signed register's value in its last digit's units ("+05515" XXXX.X -> 5515 tenths).
int reg_value(const std::string& r) { return (r[0] == '-' ? -1 : 1) * std::stoi(r.substr(1)); }

TEST(PinballNouns, DisplayedValuesAreTheErasableWords) {
  Dsky d;
  ErasableRegistry& reg = d.c.registry();
  Erasable& e = d.c.erasable();
  // P12's words as the ascent would hold them (the scales of ascent_program.hpp).
  const auto& vthetad = reg.allocate("VTHETAD", 2, 7, "m/cs");
  const auto& rdotd = reg.allocate("RDOTD", 2, 7, "m/cs");
  const auto& tgo = reg.allocate("TGO", 2, 17, "cs");
  const auto& rn = reg.allocate("RN", 6, 24, "m");
  const auto& vn = reg.allocate("VN", 6, 7, "m/cs");
  const auto& unplane = reg.allocate("UNPLANE", 6, 1, "");
  write_dp(e, vthetad, 16.8101);   // 5515.12 ft/s
  write_dp(e, rdotd, -0.0389);     // -12.76 ft/s
  write_dp(e, tgo, 24307.0);       // 4 min 03.07 s
  const double r[3] = {1.70e6, 3.1e5, -2.7e4}, v[3] = {-3.2, 16.1, 0.21}, u[3] = {0.0, 0.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    write_dp(e, rn, r[i], i);
    write_dp(e, vn, v[i], i);
    write_dp(e, unplane, u[i] * 0.999999, i);
  }
  d.run_s(0.2);
  auto s = after(d, "V06N76E");
  EXPECT_FALSE(d.pin->opr_err());
  const double fps = 100.0 / 0.3048;
  // Truncated toward zero as DSPDECVN's digits are; within one count for the SF constant's LSB.
  EXPECT_NEAR(reg_value(s.r1), std::trunc(read_dp(e, vthetad) * fps * 10), 1.0);
  EXPECT_NEAR(reg_value(s.r2), std::trunc(read_dp(e, rdotd) * fps * 10), 1.0);
  EXPECT_NEAR(reg_value(s.r3), std::trunc(read_dp(e, *reg.find("XRANGE")) / 1852.0 * 10), 1.0);
  // XRANGE itself: RN . UNPLANE, the second method in double.
  EXPECT_NEAR(read_dp(e, *reg.find("XRANGE")), -2.7e4 * 0.999999, 0.5);
  s = after(d, "V06N77E");
  EXPECT_EQ(s.r1, "+04 03") << "MMbSS: 24,307 cs is 4 min 03 s";
  EXPECT_NEAR(reg_value(s.r2), std::trunc(read_dp(e, vn, 2) * fps * 10), 1.0) << "YDOT = VN . UNPLANE";
}

// N54 from the words P20 keeps: the CSM's stored state at SERVICER's time (Kepler over zero time),
// range, range rate and the line of sight's elevation, against the same geometry in double.
TEST(PinballNouns, N54IsTheRangeRangeRateAndThetaOfTheStoredStates) {
  Dsky d;
  ErasableRegistry& reg = d.c.registry();
  Erasable& e = d.c.erasable();
  const auto& rn = reg.allocate("RN", 6, 24, "m");
  const auto& vn = reg.allocate("VN", 6, 7, "m/cs");
  const auto& pt = reg.allocate("PIPTIME", 2, 28, "cs");
  const auto& rc = reg.allocate("RCSM", 6, 27, "m");
  const auto& vc = reg.allocate("VCSM", 6, 5, "m/cs");
  const auto& tc = reg.allocate("TCSM", 2, 28, "cs");
  const auto& mum = reg.allocate("MUM", 2, 36, "m^3/cs^2");
  const double r_l[3] = {1.7600e6, 0.0, 0.0}, v_l[3] = {0.0, 16.50, 0.0};      // m, m/cs
  const double r_c[3] = {1.7700e6, 6.0e4, 1.0e3}, v_c[3] = {-0.55, 16.45, 0.0};  // 60 km ahead, 10 km above
  for (int i = 0; i < 3; ++i) {
    write_dp(e, rn, r_l[i], i);
    write_dp(e, vn, v_l[i], i);
    write_dp(e, rc, r_c[i], i);
    write_dp(e, vc, v_c[i], i);
  }
  write_dp(e, pt, 1000.0);
  write_dp(e, tc, 1000.0);
  write_dp(e, mum, 4.9028e8);
  d.run_s(0.2);
  const auto s = after(d, "V06N54E");
  EXPECT_FALSE(d.pin->opr_err());
  double rel[3], vrel[3], range = 0;
  for (int i = 0; i < 3; ++i) {
    rel[i] = r_c[i] - r_l[i];
    vrel[i] = (v_c[i] - v_l[i]) * 100.0;  // m/s
    range += rel[i] * rel[i];
  }
  range = std::sqrt(range);
  const double rdot = (rel[0] * vrel[0] + rel[1] * vrel[1] + rel[2] * vrel[2]) / range;
  const double el_deg = std::asin(rel[0] / range) * 180.0 / M_PI;  // the LEM's up is +x here
  std::printf("N54: %s %s %s; double: %.2f nm, %.1f fps, %.2f deg\n", s.r1.c_str(), s.r2.c_str(), s.r3.c_str(),
              range / 1852.0, rdot / 0.3048, el_deg);
  EXPECT_NEAR(reg_value(s.r1) / 100.0, range / 1852.0, 0.011);      // XXX.XX nm
  EXPECT_NEAR(reg_value(s.r2) / 10.0, rdot / 0.3048, 0.11);         // XXXX.X ft/s
  EXPECT_NEAR(reg_value(s.r3) / 100.0, el_deg, 0.011 + 0.01);       // XXX.XX deg; ARCSIN's error
}

// N62, the ascent's monitor: speed, altitude rate and height above the pad radius of SERVICER's
// state, against the same geometry in double.
TEST(PinballNouns, N62IsSpeedAltitudeRateAndHeightAbovePad) {
  Dsky d;
  ErasableRegistry& reg = d.c.registry();
  Erasable& e = d.c.erasable();
  const auto& rn = reg.allocate("RN", 6, 24, "m");
  const auto& vn = reg.allocate("VN", 6, 7, "m/cs");
  const auto& rls = reg.allocate("RLS", 6, 24, "m");
  const double r[3] = {1.2e6, 1.25e6, 4.0e3}, v[3] = {-9.1, 8.6, 0.12}, site[3] = {1.23e6, 1.2e6, 1.1e4};  // m, m/cs
  for (int i = 0; i < 3; ++i) {
    write_dp(e, rn, r[i], i);
    write_dp(e, vn, v[i], i);
    write_dp(e, rls, site[i], i);
  }
  d.run_s(0.2);
  const auto s = after(d, "V06N62E");
  EXPECT_FALSE(d.pin->opr_err());
  const double rmag = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double speed_fps = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) * 100.0 / 0.3048;
  const double hdot_fps = (r[0] * v[0] + r[1] * v[1] + r[2] * v[2]) / rmag * 100.0 / 0.3048;
  const double h_ft = (rmag - std::sqrt(site[0] * site[0] + site[1] * site[1] + site[2] * site[2])) / 0.3048;
  std::printf("N62: %s %s %s; double: %.1f fps, %.1f fps, %.0f ft\n", s.r1.c_str(), s.r2.c_str(), s.r3.c_str(),
              speed_fps, hdot_fps, h_ft);
  // Truncated to the last digit; B24 m words hold a height to about 1/16 m (0.2 ft) and their
  // difference to two of those.
  EXPECT_NEAR(reg_value(s.r1) / 10.0, speed_fps, 0.11);  // XXXX.X ft/s
  EXPECT_NEAR(reg_value(s.r2) / 10.0, hdot_fps, 0.11);   // XXXX.X ft/s
  EXPECT_NEAR(reg_value(s.r3), h_ft, 1.5);               // XXXXX. ft
}

}  // namespace
}  // namespace lgc
