// The round trip's writing half: a point-mass flight, a seeded GNSS noise model and the
// FlySight 2 TRACK.CSV text (round_trip.hpp).
#include <cmath>

#include <fmt/format.h>

#include "atmosphere/atmosphere.hpp"
#include "common/error.hpp"
#include "common/random.hpp"
#include "common/units.hpp"
#include "jumplog/climb_and_canopy.hpp"
#include "jumplog/point_mass.hpp"
#include "jumplog/round_trip.hpp"
#include "jumplog/utc_time.hpp"

namespace sitfly::jumplog {
namespace {

/// Mean earth radius (IUGG), m: north/east metres to degrees for the track's lat/lon.
constexpr double kEarthMeanRadius_m = 6371008.8;

struct State {
  Eigen::Vector3d p_NEh = Eigen::Vector3d::Zero();  // north, east, altitude
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      // NED
};

}  // namespace

TrackPoint track_point(double t_s, double north_m, double east_m, double altitude_m,
                       const Eigen::Vector3d& v_W_mps, double lat0_deg, double lon0_deg) {
  TrackPoint p;
  p.t_s = t_s;
  p.lat_deg = lat0_deg + rad_to_deg(north_m / kEarthMeanRadius_m);
  p.lon_deg = lon0_deg + rad_to_deg(east_m / (kEarthMeanRadius_m * std::cos(deg_to_rad(lat0_deg))));
  p.hmsl_m = altitude_m;
  p.v_W_mps = v_W_mps;
  p.satellites = 20;
  return p;
}

Eigen::Vector2d north_east_m(double lat_deg, double lon_deg, double lat0_deg, double lon0_deg) {
  return {deg_to_rad(lat_deg - lat0_deg) * kEarthMeanRadius_m,
          deg_to_rad(lon_deg - lon0_deg) * kEarthMeanRadius_m * std::cos(deg_to_rad(lat0_deg))};
}

std::vector<TrackPoint> fly_point_mass(const PointMassFlight& f, double lat0_deg, double lon0_deg) {
  const atmosphere::Us1976 air;
  std::vector<TrackPoint> out;
  const auto emit = [&](double t, const State& s) {
    out.push_back(track_point(t, s.p_NEh.x(), s.p_NEh.y(), s.p_NEh.z(), s.v, lat0_deg, lon0_deg));
  };
  State s;
  s.p_NEh.z() = f.exit_altitude_m;
  s.v = f.v0_W_mps;
  double t = 0.0;
  const double dt = f.step_s;
  const auto per_output = std::max(1L, std::lround(f.output_s / dt));
  long step = 0;
  // In the aircraft: level flight at v0 (horizontal part) until the exit.
  const Eigen::Vector3d v_plane(f.v0_W_mps.x(), f.v0_W_mps.y(), 0.0);
  while (t < f.before_exit_s - 1e-9) {
    if (step % per_output == 0) {
      State in_plane = s;
      in_plane.v = v_plane;
      emit(t, in_plane);
    }
    s.p_NEh.x() += v_plane.x() * dt;
    s.p_NEh.y() += v_plane.y() * dt;
    t += dt;
    ++step;
  }
  // Freefall, then the canopy opening (drag area ramped over open_s, no lift).
  double t_deploy = -1.0;
  const auto areas = [&](double tau, double h, double& kd, double& kl) {
    if (t_deploy < 0.0 && h <= f.deploy_altitude_m) {
      t_deploy = tau;
    }
    if (t_deploy < 0.0) {
      kd = f.drag_area_per_kg_m2pkg;
      kl = f.lift_area_per_kg_m2pkg;
      return;
    }
    const double x = std::min(1.0, (tau - t_deploy) / f.open_s);
    kd =
        f.drag_area_per_kg_m2pkg + x * (f.canopy_drag_area_per_kg_m2pkg - f.drag_area_per_kg_m2pkg);
    kl = (1.0 - x) * f.lift_area_per_kg_m2pkg;
  };
  const auto deriv = [&](double tau, const State& x) {
    const double h = x.p_NEh.z();
    const auto a = air.at(h);
    const Eigen::Vector2d w = f.wind.at(h);
    double kd = 0.0, kl = 0.0;
    areas(tau, h, kd, kl);
    State d;
    d.p_NEh = Eigen::Vector3d(x.v.x(), x.v.y(), -x.v.z());
    d.v = detail::point_mass_acceleration(kd, kl, x.v, w.x(), w.y(), a.density_kgm3,
                                          atmosphere::gravity_mps2(h));
    return d;
  };
  const auto axpy = [](const State& x, double h, const State& d) {
    State y;
    y.p_NEh = x.p_NEh + h * d.p_NEh;
    y.v = x.v + h * d.v;
    return y;
  };
  while (s.p_NEh.z() > f.ground_altitude_m) {
    if (step % per_output == 0) {
      emit(t, s);
    }
    // Classical RK4 (Hairer, Norsett & Wanner, Solving ODEs I, II.1).
    const State k1 = deriv(t, s);
    const State k2 = deriv(t + dt / 2, axpy(s, dt / 2, k1));
    const State k3 = deriv(t + dt / 2, axpy(s, dt / 2, k2));
    const State k4 = deriv(t + dt, axpy(s, dt, k3));
    s.p_NEh += dt / 6 * (k1.p_NEh + 2 * k2.p_NEh + 2 * k3.p_NEh + k4.p_NEh);
    s.v += dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    t += dt;
    ++step;
    if (t > 3600.0) {
      throw Error("point-mass flight: still in the air after an hour (check the drag areas)");
    }
  }
  // Landed: standing still.
  s.p_NEh.z() = f.ground_altitude_m;
  s.v.setZero();
  const double t_land = t;
  while (t < t_land + f.after_landing_s) {
    if (step % per_output == 0) {
      emit(t, s);
    }
    t += dt;
    ++step;
  }
  return out;
}

std::vector<TrackPoint> with_climb_and_canopy(const std::vector<TrackPoint>& freefall,
                                              const WindKnots& wind, const ClimbAndCanopy& o,
                                              double* time_shift_s, double lat0_deg,
                                              double lon0_deg) {
  if (freefall.size() < 2) {
    throw Error("climb and canopy: the freefall track needs at least two points");
  }
  const atmosphere::Us1976 air;
  const double rho0 = atmosphere::kSeaLevelDensity_kgm3;
  const auto true_speed = [&](double v_e, double h) {
    return v_e * std::sqrt(rho0 / air.at(h).density_kgm3);
  };
  const double dt = o.output_s;
  const TrackPoint& exit = freefall.front();
  const double h_exit = exit.hmsl_m;
  // The climb and the jump run in north/east metres from the takeoff.
  struct Point {
    double n, e, h;
    Eigen::Vector3d v;
  };
  std::vector<Point> climb;
  Point p{0.0, 0.0, o.ground_altitude_m, Eigen::Vector3d::Zero()};
  double psi = 0.0;
  while (p.h < h_exit) {
    const Eigen::Vector2d w = wind.at(p.h);
    const double V = true_speed(o.aircraft_airspeed_mps, p.h);
    p.v = Eigen::Vector3d(w.x() + V * std::cos(psi), w.y() + V * std::sin(psi), -o.climb_rate_mps);
    climb.push_back(p);
    p.n += p.v.x() * dt;
    p.e += p.v.y() * dt;
    p.h += o.climb_rate_mps * dt;
    psi += deg_to_rad(o.aircraft_turn_rate_dps) * dt;
  }
  const Eigen::Vector3d v_run(exit.v_W_mps.x(), exit.v_W_mps.y(), 0.0);
  const auto run_steps = static_cast<long>(std::lround(o.jump_run_s / dt));
  p.h = h_exit;
  for (long k = 0; k < run_steps; ++k) {
    p.v = v_run;
    climb.push_back(p);
    p.n += v_run.x() * dt;
    p.e += v_run.y() * dt;
  }
  // Shift the climb so that it ends where the freefall starts.
  const Eigen::Vector2d ne_exit = north_east_m(exit.lat_deg, exit.lon_deg, lat0_deg, lon0_deg);
  const double shift_n = ne_exit.x() - p.n, shift_e = ne_exit.y() - p.e;
  std::vector<TrackPoint> out;
  double t = 0.0;
  for (const Point& c : climb) {
    out.push_back(track_point(t, c.n + shift_n, c.e + shift_e, c.h, c.v, lat0_deg, lon0_deg));
    t += dt;
  }
  const double t_shift = t - exit.t_s;
  if (time_shift_s != nullptr) {
    *time_shift_s = t_shift;
  }
  for (const TrackPoint& f : freefall) {
    TrackPoint q = f;
    q.t_s += t_shift;
    out.push_back(q);
  }
  // The opening, then the canopy's turns down to the ground, then standing still.
  const TrackPoint& last = freefall.back();
  const Eigen::Vector2d ne_last = north_east_m(last.lat_deg, last.lon_deg, lat0_deg, lon0_deg);
  Point c{ne_last.x(), ne_last.y(), last.hmsl_m, last.v_W_mps};
  t = last.t_s + t_shift;
  psi = 0.0;
  const auto canopy_velocity = [&](double h, double heading) {
    const Eigen::Vector2d w = wind.at(h);
    const double V = true_speed(o.canopy_airspeed_mps, h);
    return Eigen::Vector3d(w.x() + V * std::cos(heading), w.y() + V * std::sin(heading),
                           true_speed(o.canopy_descent_mps, h));
  };
  const Eigen::Vector3d v_open = last.v_W_mps;
  double since_open = 0.0;
  while (c.h > o.ground_altitude_m) {
    since_open += dt;
    t += dt;
    const double x = std::min(1.0, since_open / o.opening_s);
    const Eigen::Vector3d v = (1.0 - x) * v_open + x * canopy_velocity(c.h, psi);
    c.n += v.x() * dt;
    c.e += v.y() * dt;
    c.h -= v.z() * dt;
    psi += deg_to_rad(o.canopy_turn_rate_dps) * dt;
    out.push_back(
        track_point(t, c.n, c.e, std::max(c.h, o.ground_altitude_m), v, lat0_deg, lon0_deg));
  }
  const double t_land = t;
  while (t < t_land + o.after_landing_s) {
    t += dt;
    out.push_back(
        track_point(t, c.n, c.e, o.ground_altitude_m, Eigen::Vector3d::Zero(), lat0_deg, lon0_deg));
  }
  return out;
}

std::vector<TrackPoint> add_gnss_noise(std::vector<TrackPoint> track, const NoiseModel& noise,
                                       std::uint64_t seed) {
  Rng rng(seed);
  const auto n = [&rng] { return rng.normal(); };
  Eigen::Vector3d e_v = Eigen::Vector3d::Zero();
  double t_prev = track.empty() ? 0.0 : track.front().t_s;
  for (TrackPoint& p : track) {
    // AR(1) velocity errors of correlation time tau (white for tau = 0): e_k = a e_k-1 +
    // sqrt(1 - a^2) sigma n_k, a = exp(-dt / tau), stationary from the first sample
    // (e_0 = sigma n_0).
    const double a = noise.velocity_correlation_s > 0.0 && &p != &track.front()
                         ? std::exp(-(p.t_s - t_prev) / noise.velocity_correlation_s)
                         : 0.0;
    t_prev = p.t_s;
    const double dn = noise.hacc_m * n();
    const double de = noise.hacc_m * n();
    p.lat_deg += rad_to_deg(dn / kEarthMeanRadius_m);
    p.lon_deg += rad_to_deg(de / (kEarthMeanRadius_m * std::cos(deg_to_rad(p.lat_deg))));
    p.hmsl_m += noise.vacc_m * n();
    for (int c = 0; c < 3; ++c) {
      e_v[c] = a * e_v[c] + std::sqrt(1.0 - a * a) * noise.sacc_mps * n();
      p.v_W_mps[c] += e_v[c];
    }
    p.hacc_m = noise.hacc_m;
    p.vacc_m = noise.vacc_m;
    p.sacc_mps = noise.sacc_mps;
    p.satellites = noise.satellites;
  }
  return track;
}

std::string flysight2_track_csv(const std::vector<TrackPoint>& track,
                                const std::string& start_utc) {
  const auto t0 = detail::parse_utc_us(start_utc);
  if (!t0) {
    throw Error(fmt::format("FlySight 2 track: start time '{}' is not ISO 8601 UTC", start_utc));
  }
  std::string out =
      "$FLYS,1\r\n$VAR,FIRMWARE_VER,sitfly-simulated\r\n$VAR,DEVICE_ID,sitfly\r\n"
      "$VAR,SESSION_ID,simulated\r\n"
      "$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV\r\n"
      "$UNIT,GNSS,,deg,deg,m,m/s,m/s,m/s,m,m,m/s,\r\n$DATA\r\n";
  out.reserve(out.size() + track.size() * 110);
  for (const TrackPoint& p : track) {
    const auto us = *t0 + std::llround(p.t_s * 1e6);
    fmt::format_to(std::back_inserter(out),
                   "$GNSS,{},{:.7f},{:.7f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{}\r\n",
                   detail::format_utc_ms(us), p.lat_deg, p.lon_deg, p.hmsl_m, p.v_W_mps.x(),
                   p.v_W_mps.y(), p.v_W_mps.z(), p.hacc_m, p.vacc_m, p.sacc_mps, p.satellites);
  }
  return out;
}

std::vector<SensorPoint> add_sensor_noise(std::vector<SensorPoint> sensor, const SensorNoise& noise,
                                          std::uint64_t seed) {
  Rng rng(seed);
  for (SensorPoint& p : sensor) {
    for (int c = 0; c < 3; ++c) {
      p.w_D_radps[c] += noise.gyro_radps * rng.normal();
      p.f_D_mps2[c] += noise.accel_mps2 * rng.normal();
      p.B_D_gauss[c] += noise.mag_gauss * rng.normal();
    }
  }
  return sensor;
}

std::string flysight2_sensor_csv(const std::vector<SensorPoint>& sensor,
                                 const std::string& start_utc) {
  const auto t0 = detail::parse_utc_us(start_utc);
  if (!t0) {
    throw Error(
        fmt::format("FlySight 2 sensor log: start time '{}' is not ISO 8601 UTC", start_utc));
  }
  // Uptime = track time + kUptime0_s; $TIME rows (GPS week and time of week, GPS = UTC +
  // ReadOptions::gps_minus_utc_s's default 0, the unit's own convention) once a second.
  constexpr double kUptime0_s = 100.0;
  constexpr double kGpsEpochUnix_s = 315964800.0;
  constexpr double kWeek_s = 604800.0;
  std::string out =
      "$FLYS,1\r\n$VAR,FIRMWARE_VER,sitfly-simulated\r\n$VAR,DEVICE_ID,sitfly\r\n"
      "$VAR,SESSION_ID,simulated\r\n"
      "$COL,MAG,time,x,y,z,temperature\r\n$UNIT,MAG,s,gauss,gauss,gauss,deg C\r\n"
      "$COL,IMU,time,wx,wy,wz,ax,ay,az,temperature\r\n"
      "$UNIT,IMU,s,deg/s,deg/s,deg/s,g,g,g,deg C\r\n"
      "$COL,TIME,time,tow,week\r\n$UNIT,TIME,s,s,\r\n$DATA\r\n";
  out.reserve(out.size() + sensor.size() * 120);
  double next_sync_s = sensor.empty() ? 0.0 : std::floor(sensor.front().t_s);
  for (const SensorPoint& p : sensor) {
    while (next_sync_s <= p.t_s) {
      const double gps_s = static_cast<double>(*t0) * 1e-6 + next_sync_s - kGpsEpochUnix_s;
      const double week = std::floor(gps_s / kWeek_s);
      fmt::format_to(std::back_inserter(out), "$TIME,{:.3f},{:.3f},{:.0f}\r\n",
                     next_sync_s + kUptime0_s, gps_s - week * kWeek_s, week);
      next_sync_s += 1.0;
    }
    const double up = p.t_s + kUptime0_s;
    const Eigen::Vector3d w_dps = p.w_D_radps * (180.0 / kPi);
    const Eigen::Vector3d f_g = p.f_D_mps2 / kStandardGravity_mps2;
    fmt::format_to(std::back_inserter(out),
                   "$IMU,{:.3f},{:.3f},{:.3f},{:.3f},{:.5f},{:.5f},{:.5f},25.00\r\n", up, w_dps.x(),
                   w_dps.y(), w_dps.z(), f_g.x(), f_g.y(), f_g.z());
    fmt::format_to(std::back_inserter(out), "$MAG,{:.3f},{:.4f},{:.4f},{:.4f},25.0\r\n", up,
                   p.B_D_gauss.x(), p.B_D_gauss.y(), p.B_D_gauss.z());
  }
  return out;
}

}  // namespace sitfly::jumplog
