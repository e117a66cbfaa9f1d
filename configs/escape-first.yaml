# fisra-companion config for the escape first, release 21's logic (fisra eval/train --config;
# docs/avoidance.md): an escape that took over holds to clear of conflict, the well-clear
# layer flies its bounded climb or descent wherever that keeps well clear, and the FIS's
# changes are added to the ownship's heading and height, as the paper's eq. 32-33 print them.
fis_first: false
fis_reference: state
