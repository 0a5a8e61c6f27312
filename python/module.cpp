// _jamdem: the compiled half of the Python package jamdem (python/jamdem/__init__.py holds the
// documented API and calls these). Arrays cross as numpy arrays (copies), packings as the
// library's Snapshot. Errors: InputError → ValueError, FileError → OSError, SimulationError →
// jamdem.SimulationError (a RuntimeError). Runs and sweeps execute on a thread of their own
// with the GIL released, while the calling thread delivers progress reports and polls for
// signals (PyErr_CheckSignals); a signal or an exception in the progress callback cancels the
// run through execute_run's cancel hook, and that Python exception is raised.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "jamdem/jamdem.hpp"

namespace py = pybind11;

namespace jamdem::python {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Packing {
    Snapshot snapshot;
    std::int64_t timestep = 0;
};

// ---- arrays in -------------------------------------------------------------------------------

// `value` as a float64 array after checking that it holds real numbers.
Doubles real_array(const py::handle& value, const char* name) {
    const py::array a = py::array::ensure(value);
    if (!a) throw InputError(fmt::format("{}: not an array of numbers", name));
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
        throw InputError(fmt::format("{}: dtype {} is not a real number type", name,
                                     py::str(a.dtype()).cast<std::string>()));
    }
    return Doubles::ensure(a);
}

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

void check_finite(const Doubles& a, const char* name, std::size_t per_particle) {
    const double* v = a.data();
    for (py::ssize_t k = 0; k < a.size(); ++k) {
        if (!std::isfinite(v[k])) {
            throw InputError(fmt::format("{}: particle {}: '{}' is not a finite number", name,
                                         static_cast<std::size_t>(k) / per_particle, v[k]));
        }
    }
}

// Per-particle (N,) or (N, 3) array of real, finite numbers.
Doubles particle_array(const py::handle& value, const char* name, std::size_t n, bool vectors) {
    Doubles a = real_array(value, name);
    const bool ok = vectors ? a.ndim() == 2 && a.shape(1) == 3 : a.ndim() == 1;
    if (!ok || (n != 0 && static_cast<std::size_t>(a.shape(0)) != n)) {
        throw InputError(fmt::format("{}: shape {} must be {}", name, shape_text(a),
                                     vectors ? fmt::format("({}, 3)", n ? std::to_string(n) : "N")
                                             : fmt::format("({},)", n ? std::to_string(n) : "N")));
    }
    check_finite(a, name, vectors ? 3 : 1);
    return a;
}

// Species by distinct radius, largest first (relative tolerance 1e-6).
std::vector<Species> species_by_radius(const std::vector<double>& radius) {
    std::vector<double> sizes = radius;
    std::sort(sizes.begin(), sizes.end(), std::greater<>());
    std::vector<double> classes;  // the largest radius of each class
    for (double r : sizes) {
        if (classes.empty() || classes.back() - r > 1e-6 * classes.back()) classes.push_back(r);
    }
    if (classes.size() > 255) {
        throw InputError(fmt::format("radii: {} distinct sizes; at most 255 species (pass "
                                     "species explicitly)", classes.size()));
    }
    std::vector<Species> out(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i) {
        std::size_t c = 0;
        while (classes[c] - radius[i] > 1e-6 * classes[c]) ++c;
        out[i] = static_cast<Species>(c);
    }
    return out;
}

Packing make_packing(const py::handle& positions, const py::handle& radii, const py::handle& box,
                     const py::handle& species, const py::handle& velocities,
                     const py::handle& masses, double density, std::int64_t timestep) {
    const Doubles r = particle_array(positions, "positions", 0, true);
    const auto n = static_cast<std::size_t>(r.shape(0));
    if (n == 0) throw InputError("positions: a packing needs at least one particle");
    const Doubles rad = particle_array(radii, "radii", n, false);

    const Doubles b = real_array(box, "box");
    if (b.ndim() == 2 && b.shape(0) == 3 && b.shape(1) == 3) {
        throw InputError("box: triclinic boxes are not supported (jamdem needs an orthorhombic "
                         "periodic box: lengths (3,) or bounds (lo, hi) of shape (2, 3))");
    }
    const bool bounds = b.ndim() == 2 && b.shape(0) == 2 && b.shape(1) == 3;
    if (!(bounds || (b.ndim() == 1 && b.shape(0) == 3))) {
        throw InputError(fmt::format("box: shape {} must be (3,) (lengths) or (2, 3) (lo, hi)",
                                     shape_text(b)));
    }
    check_finite(b, "box", 3);
    const double* bv = b.data();
    const Vec3 lo = bounds ? Vec3{bv[0], bv[1], bv[2]} : Vec3{};
    const Vec3 hi = bounds ? Vec3{bv[3], bv[4], bv[5]} : Vec3{bv[0], bv[1], bv[2]};
    const Vec3 lengths = hi - lo;
    if (!(lengths.x > 0.0 && lengths.y > 0.0 && lengths.z > 0.0)) {
        throw InputError("box: expected box bounds 'lo hi' with hi > lo (lengths > 0)");
    }
    if (!(std::isfinite(density) && density > 0.0)) {
        throw InputError(fmt::format("density = {} must be > 0 [kg/m^3]", density));
    }

    std::vector<double> radius(rad.data(), rad.data() + n);
    std::vector<double> mass(n);
    if (!masses.is_none()) {
        const Doubles m = particle_array(masses, "masses", n, false);
        std::copy(m.data(), m.data() + n, mass.begin());
    } else {
        for (std::size_t i = 0; i < n; ++i) mass[i] = density * Particles::sphere_volume(radius[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!(radius[i] > 0.0) || !(mass[i] > 0.0)) {
            throw InputError(fmt::format("radii: particle {} (radius {}, mass {}): radius and "
                                         "mass must be positive", i, radius[i], mass[i]));
        }
    }
    std::vector<Species> kind;
    if (species.is_none()) {
        kind = species_by_radius(radius);
    } else {
        const Doubles s = particle_array(species, "species", n, false);
        for (std::size_t i = 0; i < n; ++i) {
            const double v = s.data()[i];
            if (v != std::floor(v) || v < 0 || v > 254) {
                throw InputError(fmt::format("species: particle {}: {} is not an integer in "
                                             "[0, 254]", i, v));
            }
            kind.push_back(static_cast<Species>(v));
        }
    }
    std::optional<Doubles> v;
    if (!velocities.is_none()) v = particle_array(velocities, "velocities", n, true);

    Packing out;
    out.timestep = timestep;
    out.snapshot.box = PeriodicBox(lengths);
    Particles& p = out.snapshot.particles;
    const double* rv = r.data();
    for (std::size_t i = 0; i < n; ++i) {
        // As the LAMMPS readers do: shifted to a box starting at 0, then wrapped.
        const Vec3 position = Vec3{rv[3 * i], rv[3 * i + 1], rv[3 * i + 2]} - lo;
        p.add(out.snapshot.box.wrap(position), radius[i], 1.0, kind[i]);
        p.inv_mass.back() = 1.0 / mass[i];
        if (v) p.velocity.back() = {v->data()[3 * i], v->data()[3 * i + 1], v->data()[3 * i + 2]};
    }
    return out;
}

// ---- arrays out ------------------------------------------------------------------------------

py::array_t<double> vectors_out(const std::vector<Vec3>& v) {
    py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
    double* out = a.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i) {
        out[3 * i] = v[i].x;
        out[3 * i + 1] = v[i].y;
        out[3 * i + 2] = v[i].z;
    }
    return a;
}

template <class T, class U = T>
py::array_t<U> array_out(const std::vector<T>& v) {
    py::array_t<U> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

py::object json_out(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

// ---- analysis --------------------------------------------------------------------------------

Material material_of(double stiffness, double damping, const std::string& law) {
    if (!(std::isfinite(stiffness) && stiffness > 0.0)) {
        throw InputError(fmt::format("stiffness = {} must be > 0 [N/m]", stiffness));
    }
    if (!(std::isfinite(damping) && damping >= 0.0)) {
        throw InputError(fmt::format("damping = {} must be ≥ 0 [kg/s]", damping));
    }
    Material m;
    m.stiffness = stiffness;
    m.damping = damping;
    if (law == "linear") {
        m.law = LawKind::linear;
    } else if (law == "hertz") {
        m.law = LawKind::hertz;
    } else {
        throw InputError(fmt::format("law = \"{}\" must be one of \"linear\", \"hertz\"", law));
    }
    return m;
}

py::dict analyze(const Packing& packing, double stiffness, double damping, const std::string& law,
                 double threshold, double large_diameter, int min_contacts, double strain_rate) {
    if (!(std::isfinite(threshold) && threshold >= 0.0)) {
        throw InputError(fmt::format("threshold = {} must be a finite overlap ≥ 0 [m]", threshold));
    }
    if (!(std::isfinite(large_diameter) && large_diameter >= 0.0)) {
        throw InputError(fmt::format("large_diameter = {} must be > 0 [m] (0: twice the largest "
                                     "radius)", large_diameter));
    }
    if (min_contacts < 1) {
        throw InputError(fmt::format("min_contacts = {} must be ≥ 1", min_contacts));
    }
    if (!std::isfinite(strain_rate)) {
        throw InputError(fmt::format("strain_rate = {} must be finite [1/s]", strain_rate));
    }
    const Snapshot& s = packing.snapshot;
    const int species = std::max(1, species_count(s.particles));
    // As jamdem analyze builds it: masses enter only through a restitution, which is not set.
    const ContactModel model = make_contact_model(material_of(stiffness, damping, law),
                                                  std::vector<double>(species, 1.0));
    StateAnalysisOptions options;
    options.threshold = threshold;
    options.large_diameter = large_diameter;
    options.min_contacts = min_contacts;
    options.strain_rate = strain_rate;
    StateAnalysis a;
    ContactForces forces;
    {
        py::gil_scoped_release release;
        a = analyze_state(s, model, options);
        forces = contact_forces(s, model, a.contact_network, strain_rate);
    }
    std::vector<Index> first, second;
    for (const auto& [i, j] : a.contact_network.pairs) {
        first.push_back(i);
        second.push_back(j);
    }
    const int count = a.by_species.count;
    py::array_t<double> z(std::vector<py::ssize_t>{count, count});
    for (int n = 0; n < count; ++n) {
        for (int m = 0; m < count; ++m) z.mutable_at(n, m) = a.by_species.z(n, m);
    }
    py::dict out;
    out["summary"] = json_out(to_json(a));
    out["i"] = array_out<Index, std::int64_t>(first);
    out["j"] = array_out<Index, std::int64_t>(second);
    out["overlap"] = array_out(forces.overlap);
    out["force"] = array_out(forces.force);
    out["contact_count"] = array_out<Index, std::int64_t>(a.contact_network.degree);
    out["rattler"] = array_out<std::uint8_t, bool>(a.rattler);
    out["z_nm"] = z;
    out["text"] = format_state(a);
    return out;
}

// ---- runs ------------------------------------------------------------------------------------

// Runs `work(report, cancelled)` on a thread of its own (GIL released) while this thread calls
// `progress` with each report and polls for signals. Returns work's result, or raises the
// Python exception that cancelled it, or rethrows work's exception.
template <class Result, class Report, class Work>
Result run_cancellable(const py::object& progress, Work work) {
    std::mutex mutex;
    std::condition_variable wake;
    std::deque<Report> reports;
    bool finished = false;
    std::atomic<bool> cancel{false};
    std::optional<Result> result;
    std::exception_ptr failure;
    std::optional<py::error_already_set> python_error;

    const std::function<void(const Report&)> report = [&](const Report& r) {
        if (progress.is_none()) return;
        std::lock_guard<std::mutex> lock(mutex);
        reports.push_back(r);
        wake.notify_one();
    };
    const std::function<bool()> cancelled = [&] { return cancel.load(); };
    std::thread worker;
    {
        py::gil_scoped_release release;
        worker = std::thread([&] {
            try {
                result.emplace(work(report, cancelled));
            } catch (...) {
                failure = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mutex);
            finished = true;
            wake.notify_one();
        });
    }
    for (;;) {
        std::deque<Report> batch;
        bool done = false;
        {
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lock(mutex);
            wake.wait_for(lock, std::chrono::milliseconds(100),
                          [&] { return finished || !reports.empty(); });
            batch.swap(reports);
            done = finished;
        }
        if (!python_error) {
            try {
                for (const Report& r : batch) progress(r);
                if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            } catch (py::error_already_set& e) {
                python_error.emplace(std::move(e));
                cancel = true;
            }
        }
        if (done) break;
    }
    {
        py::gil_scoped_release release;
        worker.join();
    }
    if (python_error) throw std::move(*python_error);
    if (failure) std::rethrow_exception(failure);
    return std::move(*result);
}

py::dict run_outcome(const RunOutcome& o) {
    py::dict out;
    out["resumed"] = o.resumed;
    out["already_complete"] = o.already_complete;
    out["wall_seconds"] = o.wall_seconds;
    out["jamming"] = json_out(to_json(o.branch));
    return out;
}

py::dict run(const std::string& path, const std::vector<std::string>& overrides,
             const py::object& progress) {
    const RunConfig config = read_config(path, overrides);
    resolve_run(config);  // input errors before the thread starts
    py::dict out = run_outcome(run_cancellable<RunOutcome, RunProgress>(
        progress, [&](const auto& report, const auto& cancelled) {
            return execute_run(config, report, cancelled);
        }));
    out["directory"] = config.output.directory;
    return out;
}

std::string sweep(const std::string& path, const std::vector<std::string>& overrides, int jobs,
               const py::object& progress) {
    if (jobs < 1) throw InputError(fmt::format("jobs = {} must be ≥ 1", jobs));
    const SweepConfig config = read_sweep_config(path, overrides);
    sweep_points(config);  // input errors before the thread starts
    run_cancellable<std::vector<PointResult>, SweepProgress>(
        progress, [&](const auto& report, const auto& cancelled) {
            return run_sweep(config, jobs, report, cancelled);
        });
    return config.directory;  // its tables hold the results
}

std::string sweep_tables(const std::string& path, const std::vector<std::string>& overrides) {
    const SweepConfig config = read_sweep_config(path, overrides);
    write_finished_tables(config);
    return config.directory;
}

// ---- minimisation ----------------------------------------------------------------------------

py::tuple minimize(const Packing& packing, double stiffness, const std::string& law,
                   double force_ratio, std::uint64_t max_steps, double time_step, int threads) {
    if (!(std::isfinite(force_ratio) && force_ratio > 0.0)) {
        throw InputError(fmt::format("force_ratio = {} must be > 0", force_ratio));
    }
    if (max_steps < 1) throw InputError("max_steps = 0 must be ≥ 1");
    if (threads < 1) throw InputError(fmt::format("threads = {} must be ≥ 1", threads));
    const Particles& p = packing.snapshot.particles;
    const int species = std::max(1, species_count(p));
    const std::vector<double> masses = species_min_mass(p, species);
    const Material material = material_of(stiffness, 0.0, law);
    const ContactModel model = make_contact_model(material, masses);
    const auto regimes = pair_regimes(model, masses, 0.0);
    const double dt = time_step > 0.0 ? time_step : default_time_step(regimes);
    check_time_step(dt, regimes, "time_step");
    double smallest = p.radius.front();
    for (double r : p.radius) smallest = std::min(smallest, r);
    MinimizeSettings settings;
    settings.force_ratio = force_ratio;
    settings.max_steps = max_steps;
    Packing out;
    MinimizeResult result;
    Observables final;
    {
        py::gil_scoped_release release;
        Simulation sim(p, packing.snapshot.box, model, {dt, 0.0, smallest, threads});
        result = sim.minimize(settings);
        final = sim.observe();
        out.snapshot = sim.snapshot();
        out.timestep = packing.timestep;
        // Back in the caller's order (the simulation sorts particles spatially).
        std::unordered_map<Index, Index> where;
        for (Index k = 0; k < out.snapshot.particles.size(); ++k) {
            where[out.snapshot.particles.tag[k]] = k;
        }
        std::vector<Index> order;
        for (Index t : p.tag) order.push_back(where.at(t));
        reorder(out.snapshot.particles, order);
    }
    py::dict info;
    info["steps"] = result.steps;
    info["converged"] = result.converged;
    info["time_step"] = dt;
    info["potential_energy"] = final.potential_energy;
    info["pressure"] = final.pressure;
    info["contacts"] = final.contacts;
    return py::make_tuple(out, info);
}

// ---- branch ----------------------------------------------------------------------------------

py::object jamming_point(const py::handle& phi, const py::handle& n_large,
                         const py::handle& n_small, const py::handle& z_network,
                         const py::handle& pressure) {
    const Doubles f = particle_array(phi, "phi", 0, false);
    const auto n = static_cast<std::size_t>(f.shape(0));
    const Doubles l = particle_array(n_large, "n_L", n, false);
    const Doubles s = particle_array(n_small, "n_S", n, false);
    const Doubles z = particle_array(z_network, "Z*", n, false);
    const Doubles pr = particle_array(pressure, "pressure", n, false);
    std::vector<BranchState> states(n);
    for (std::size_t k = 0; k < n; ++k) {
        states[k] = {f.data()[k], l.data()[k], s.data()[k], z.data()[k], pr.data()[k]};
    }
    std::sort(states.begin(), states.end(),
              [](const BranchState& a, const BranchState& b) { return a.phi < b.phi; });
    for (std::size_t k = 1; k < n; ++k) {
        if (!(states[k].phi > states[k - 1].phi)) {
            throw InputError(fmt::format("phi: two states have the same phi = {}; a branch needs "
                                         "distinct packing fractions", states[k].phi));
        }
    }
    return json_out(to_json(analyze_branch(states)));
}

double furnas(double x_small, double phi_rcp) {
    if (!(phi_rcp > 0.0 && phi_rcp < 1.0)) {
        throw InputError(fmt::format("phi_rcp = {} is outside the allowed range (0, 1)", phi_rcp));
    }
    if (!(x_small >= 0.0 && x_small <= 1.0)) {
        throw InputError(fmt::format("x_small = {} is outside the allowed range [0, 1]", x_small));
    }
    return furnas_phi_j(x_small, phi_rcp);
}

}  // namespace

}  // namespace jamdem::python

PYBIND11_MODULE(_jamdem, m) {
    using namespace jamdem;
    using namespace jamdem::python;
    m.doc() = "jamdem's compiled module; use the package jamdem.";
    m.attr("version") = std::string(version);

    static py::exception<SimulationError> simulation_error(m, "SimulationError",
                                                           PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr e) {
        try {
            if (e) std::rethrow_exception(e);
        } catch (const FileError& x) {
            PyErr_SetString(PyExc_OSError, x.what());
        } catch (const InputError& x) {
            PyErr_SetString(PyExc_ValueError, x.what());
        } catch (const SimulationError& x) {
            simulation_error(x.what());
        } catch (const IoError& x) {
            PyErr_SetString(PyExc_OSError, x.what());
        } catch (const BusyError& x) {
            PyErr_SetString(PyExc_BlockingIOError, x.what());
        }
    });

    py::class_<Packing>(m, "Packing")
        .def(py::init(&make_packing), py::arg("positions"), py::arg("radii"), py::arg("box"),
             py::arg("species") = py::none(), py::arg("velocities") = py::none(),
             py::arg("masses") = py::none(), py::arg("density") = 2000.0,
             py::arg("timestep") = 0)
        .def("__len__", [](const Packing& p) { return p.snapshot.particles.size(); })
        .def_property_readonly("positions",
                               [](const Packing& p) { return vectors_out(p.snapshot.particles.position); })
        .def_property_readonly("velocities",
                               [](const Packing& p) { return vectors_out(p.snapshot.particles.velocity); })
        .def_property_readonly("radii", [](const Packing& p) { return array_out(p.snapshot.particles.radius); })
        .def_property_readonly("masses",
                               [](const Packing& p) {
                                   std::vector<double> mass;
                                   for (double inv : p.snapshot.particles.inv_mass) mass.push_back(1.0 / inv);
                                   return array_out(mass);
                               })
        .def_property_readonly("species",
                               [](const Packing& p) {
                                   return array_out<Species, std::int64_t>(p.snapshot.particles.species);
                               })
        .def_property_readonly("ids",
                               [](const Packing& p) {
                                   std::vector<std::int64_t> id;
                                   for (Index t : p.snapshot.particles.tag) id.push_back(std::int64_t{t} + 1);
                                   return array_out(id);
                               })
        .def_property_readonly("box",
                               [](const Packing& p) {
                                   return vectors_out({p.snapshot.box.lengths()}).reshape({3});
                               })
        .def_property_readonly("timestep", [](const Packing& p) { return p.timestep; })
        .def_property_readonly("phi", [](const Packing& p) {
            return solid_volume(p.snapshot.particles) / p.snapshot.box.volume();
        });

    m.def("read_lammps_dump", [](const std::string& path, int frame, double density) {
        if (!(std::isfinite(density) && density > 0.0)) {
            throw InputError(fmt::format("density = {} must be > 0 [kg/m^3]", density));
        }
        std::vector<DumpFrame> frames = read_lammps_dump(path, {density});
        if (frame < 0 || static_cast<std::size_t>(frame) >= frames.size()) {
            throw InputError(fmt::format("frame = {} must be an index in [0, {}]", frame,
                                         frames.size() - 1));
        }
        DumpFrame& f = frames[static_cast<std::size_t>(frame)];
        return Packing{std::move(f.snapshot), f.timestep};
    });
    m.def("read_lammps_data", [](const std::string& path) { return Packing{read_lammps_data(path), 0}; });
    m.def("write_lammps_data", [](const Packing& p, const std::string& path) {
        write_atomically(path, lammps_data_text(p.snapshot, static_cast<std::uint64_t>(p.timestep)));
    });
    m.def("analyze", &analyze);
    m.def("run", &run);
    m.def("sweep", &sweep);
    m.def("sweep_tables", &sweep_tables);
    m.def("minimize", &minimize);
    m.def("jamming_point", &jamming_point);
    m.def("furnas", &furnas);

    py::class_<RunProgress>(m, "RunProgress")
        .def_readonly("phase", &RunProgress::phase)
        .def_readonly("phi", &RunProgress::phi)
        .def_readonly("steps_per_second", &RunProgress::steps_per_second)
        .def_readonly("eta_seconds", &RunProgress::eta_seconds)
        .def_readonly("states", &RunProgress::states);
    py::class_<SweepProgress>(m, "SweepProgress")
        .def_readonly("done", &SweepProgress::done)
        .def_readonly("total", &SweepProgress::total)
        .def_readonly("eta_seconds", &SweepProgress::eta_seconds);
}
