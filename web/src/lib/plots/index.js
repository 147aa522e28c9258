// The explorer's plots, in page order: each module a factory returning a plot,
//   {key, title, howTo (one line: how to read it, for a newcomer), needs (the series it reads, by the core's names), shown(view)?,
//    spec(view) (the figure: uPlot series, bands, y label), caption(view)?,
//    where view = {info, labels, focus (the index of the policy the belief views follow)},
//    render(frame) -> {data, summary, tableColumns?}}
// where render is pure: it reads the episode store and writes nothing. Adding
// a plot is its module and one line here (params.js's `plots=` knows it then).
import rewardPlot from './reward.js';
import regretPlot from './regret.js';
import bestPlot from './best.js';
import entropyPlot from './entropy.js';
import itemsPlot from './items.js';
import teachersPlot from './teachers.js';
import rationalityPlot from './rationality.js';
import seedsPlot from './seeds.js';

export const EPISODE_PLOTS = [rewardPlot(), regretPlot(), bestPlot(), entropyPlot(), itemsPlot(), teachersPlot(), rationalityPlot()];
export const SEEDS_PLOT = seedsPlot();
export const PLOT_KEYS = EPISODE_PLOTS.map((p) => p.key);
// Every series some plot reads.
export const PLOT_NEEDS = [...new Set(EPISODE_PLOTS.flatMap((p) => p.needs))];
