#!/usr/bin/env bash
# Rebuilds every picture in results/ from the committed transfer functions and scenes.
# Needs build/voxscope and ../shared/data beside the checkout; the app screenshots need a
# display (run under xvfb-run -a when there is none). Usage: results/reproduce.sh
set -euo pipefail
cd "$(dirname "$0")"
voxscope=../build/voxscope
data=../../shared/data
render() {  # name, volume, options...
    local name=$1 volume=$2
    shift 2
    "$voxscope" render "$data/$volume" -o "$name.png" "$@"
    "$voxscope" --scene "$name.scene.json" --screenshot "$name-app.png"
}
render lobster lobster.raw --tf lobster.json --mode dvr --azimuth 30 --elevation 20 --size 512x512
render head head.raw --tf head.json --mode dvr --azimuth 100 --elevation 10 --size 512x512
render tooth tooth.raw --tf tooth.json --mode dvr --azimuth 120 --elevation 15 --size 512x512
render cthead16 cthead16.raw --tf cthead16.json --mode dvr --azimuth 30 --elevation 20 --size 512x512
render aneurism aneurism.raw --tf aneurism.json --mode mip --azimuth 30 --elevation 20 --size 512x512
render mr-b0dwi formats/dicom/mr-b0dwi --tf mr-b0dwi.json --mode dvr --azimuth 30 --elevation 20 --distance 2.2 --size 512x512
render cthead16-iso cthead16.raw --tf cthead16-iso.json --mode iso --iso 1424 --azimuth 20 --elevation 10 --size 512x512
render cthead16-clip cthead16.raw --tf cthead16-clip.json --clip 1,0,0,0 --azimuth -60 --elevation 15 --size 512x512
render pancreas16-minip pancreas16.raw --tf pancreas16-minip.json --mode minip --crop 0.08,0.92,0.3,0.62,0,1 --azimuth 0 --elevation 89 --size 512x512
